"""Rotation inputs for gprot's tests: every input form, ordinary values and the cases that pick a
particular branch of the library (gimbal lock of each sequence, each largest diagonal entry of a matrix,
half turns, angles at multiples of a quarter turn and a hair beside them). Deterministic for a seed."""

import math
import random

SEQUENCES = [
    "gp_EulerAngles", "gp_YawPitchRoll",
    "gp_Extrinsic_XYZ", "gp_Extrinsic_XZY", "gp_Extrinsic_YZX", "gp_Extrinsic_YXZ", "gp_Extrinsic_ZXY",
    "gp_Extrinsic_ZYX",
    "gp_Intrinsic_XYZ", "gp_Intrinsic_XZY", "gp_Intrinsic_YZX", "gp_Intrinsic_YXZ", "gp_Intrinsic_ZXY",
    "gp_Intrinsic_ZYX",
    "gp_Extrinsic_XYX", "gp_Extrinsic_XZX", "gp_Extrinsic_YZY", "gp_Extrinsic_YXY", "gp_Extrinsic_ZYZ",
    "gp_Extrinsic_ZXZ",
    "gp_Intrinsic_XYX", "gp_Intrinsic_XZX", "gp_Intrinsic_YZY", "gp_Intrinsic_YXY", "gp_Intrinsic_ZXZ",
    "gp_Intrinsic_ZYZ",
]

# gp_EulerAngles (intrinsic ZXZ) and the proper Euler orders: the middle angle locks at 0 and pi;
# the Tait-Bryan orders (and gp_YawPitchRoll) lock at +-pi/2.
PROPER = {0} | set(range(14, 26))

HAIR = 1e-9          # beside a special angle, still inside the locked branch for some inputs
EPS16 = 16 * 2.0 ** -52  # the library's gimbal threshold on cos(beta)


def hx(value):
    return float(value).hex()


def quat_to_matrix(x, y, z, w):
    """Rotation matrix of a unit quaternion (row by row), in double: orthonormal to about 1e-16."""
    return [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
            2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
            2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]


def random_unit_quat(rng):
    while True:
        q = [rng.gauss(0, 1) for _ in range(4)]
        n = math.sqrt(sum(c * c for c in q))
        if n > 1e-3:
            return [c / n for c in q]


def special_angles():
    base = [0.0, math.pi / 2, -math.pi / 2, math.pi, -math.pi, math.pi / 4, 2 * math.pi, 1e-12]
    return base + [a + HAIR for a in base[:5]] + [a - HAIR for a in base[:5]]


def axis_angle_lines(rng, count):
    lines = []
    axes = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (1, 1, 0), (1, 1, 1), (0.0, 0.0, 1e-3), (3, -4, 12)]
    for axis in axes:
        for angle in special_angles():
            lines.append("%s %s %s %s" % (hx(axis[0]), hx(axis[1]), hx(axis[2]), hx(angle)))
    for _ in range(count):
        axis = [rng.uniform(-10, 10) for _ in range(3)]
        angle = rng.uniform(-4 * math.pi, 4 * math.pi)
        lines.append(" ".join(hx(v) for v in axis + [angle]))
    return lines


def quat_lines(rng, count):
    lines = ["0 0 0 1", "0 0 0 -1", "1 0 0 0", "0 1 0 0", "0 0 1 0", "0.5 0.5 0.5 0.5", "1 1 1 1",
             "2 0 0 2", "1e-3 0 0 1e-3"]
    for _ in range(count):
        q = random_unit_quat(rng)
        if rng.random() < 0.3:
            scale = rng.uniform(0.1, 10)
            q = [c * scale for c in q]
        lines.append(" ".join(hx(c) for c in q))
    return lines


def matrix_lines(rng, count):
    lines = []
    # The 24 rotations that permute the axes (entries 0 and +-1), among them the half turns whose
    # trace is -1 and whose largest diagonal entry is each of the three.
    import itertools
    for perm in itertools.permutations(range(3)):
        for signs in itertools.product((1, -1), repeat=3):
            m = [0.0] * 9
            for row in range(3):
                m[3 * row + perm[row]] = float(signs[row])
            det = (m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6])
                   + m[2] * (m[3] * m[7] - m[4] * m[6]))
            if det > 0:
                lines.append(" ".join("%g" % v for v in m))
    # the seed: a quarter turn about X as OCCT's GetMatrix prints it
    lines.append("1 0 0 0 0x1p-52 -1 0 1 0x1p-52")
    for _ in range(count):
        lines.append(" ".join(hx(v) for v in quat_to_matrix(*random_unit_quat(rng))))
    return lines


def euler_lines(rng, seq, count):
    lines = []
    locks = [0.0, math.pi, -math.pi] if seq in PROPER else [math.pi / 2, -math.pi / 2]
    for lock in locks:
        for beta in (lock, lock + HAIR, lock - HAIR, lock + EPS16, lock - EPS16):
            for alpha, gamma in ((0.3, -0.7), (0.0, 0.0), (-2.5, 2.5), (math.pi, -math.pi / 2)):
                lines.append("%s %s %s" % (hx(alpha), hx(beta), hx(gamma)))
    for angles in ((0, 0, 0), (math.pi / 2, 0, 0), (0, 0, math.pi / 2), (math.pi, math.pi, math.pi)):
        lines.append(" ".join(hx(a) for a in angles))
    for _ in range(count):
        lines.append(" ".join(hx(rng.uniform(-math.pi, math.pi)) for _ in range(3)))
    return lines


def degree_lines(rng, fields, count):
    """Angles in degrees: round values (multiples of 15, 30, 45, 90) and random ones."""
    lines = []
    round_values = [0, 15, 30, 45, 60, 90, 120, 180, -90, -45, 270, 360, 0.1, 89.9999999]
    for _ in range(count):
        lines.append(" ".join(str(rng.choice(round_values)) for _ in range(fields)))
    for _ in range(count):
        lines.append(" ".join(repr(rng.uniform(-360, 360)) for _ in range(fields)))
    return lines


def cases(seed, count):
    """(name, gprot form, golden form, deg, lines) for every input form."""
    rng = random.Random(seed)
    result = [
        ("axis-angle", "axis-angle", "axis-angle", False, axis_angle_lines(rng, count)),
        ("quat", "quat", "quat", False, quat_lines(rng, count)),
        ("matrix", "matrix", "matrix", False, matrix_lines(rng, count)),
    ]
    wxyz = []
    for line in quat_lines(rng, count // 4):
        x, y, z, w = line.split()
        wxyz.append(" ".join((w, x, y, z)))
    result.append(("quat-wxyz", "quat-wxyz", "quat-wxyz", False, wxyz))
    for index, name in enumerate(SEQUENCES):
        result.append(("euler-" + name, "euler:" + name, "euler:%d" % index, False,
                       euler_lines(rng, index, count // 4)))
    deg_axis = ["1 0 0 90", "0 1 0 90", "0 0 1 90", "1 1 1 120", "1 0 0 180", "0 0 1 -30"]
    for line in degree_lines(rng, 1, count // 4):
        axis = [rng.choice((0, 1, -1, 0.5)) for _ in range(3)]
        if axis == [0, 0, 0]:
            axis = [0, 0, 1]
        deg_axis.append("%s %s %s %s" % (axis[0], axis[1], axis[2], line))
    result.append(("axis-angle-deg", "axis-angle", "axis-angle", True, deg_axis))
    for index in (0, 1, 2, 13, 18, 25):
        name = SEQUENCES[index]
        result.append(("euler-deg-" + name, "euler:" + name.lower()[3:], "euler:%d" % index, True,
                       ["0 90 0", "30 0 0", "0 0 90", "90 90 90"] + degree_lines(rng, 3, count // 8)))
    return result
