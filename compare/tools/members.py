#!/usr/bin/env python3
"""List the public members of TKMath-lite's headers in scope, as the comparison suite names them.

Each line is "Class::Name(T1, T2, ...)" plus " const" for a const member function, where each Ti is a
parameter type as declared, without a leading "const", a trailing "&", the parameter name and any default.
Free functions and operators declared in a class's header are listed under that class.

  members.py inc/gp_Vec.hxx          the ids of one header
  members.py --all inc               the ids of every header of inc/ (what the coverage check requires)
"""
import os
import re
import sys

# Names that are no members of the API: macro invocations (DEFINE_STANDARD_EXCEPTION, ...) and the library's
# own helpers (TKMathLite_*).
NOT_API = re.compile(r"^(?:[A-Z][A-Z0-9]*_[A-Z0-9_]+|TKMathLite_\w*)\(")

# Words that open a declaration which is no member function.
NOT_MEMBERS = ("friend", "typedef", "using", "enum", "class", "struct", "template")

# Macros of OCCT's headers that declare members, with the names of the members they declare (in the macro's
# order): the GLSL-style swizzles of the NCollection vectors, e.g. NCOLLECTION_VEC_COMPONENTS_2D(x, y) declares
# xy() const and yx() const.
MEMBER_MACROS = {
    "NCOLLECTION_VEC_COMPONENTS_2D": ((0, 1), (1, 0)),
    "NCOLLECTION_VEC_COMPONENTS_3D": ((0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 1, 0), (2, 0, 1)),
}


def expand_member_macros(text):
    """Replaces each use of a MEMBER_MACROS macro by declarations of the members it defines."""
    def expand(match):
        args = [arg.strip() for arg in match.group(2).split(",")]
        return " ".join("%s() const;" % "".join(args[i] for i in order) for order in MEMBER_MACROS[match.group(1)])
    pattern = r"\b(%s)\s*\(([^()]*)\)" % "|".join(MEMBER_MACROS)
    return re.sub(pattern, expand, text)


def strip_comments_and_directives(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    lines = []
    continued = False
    for line in text.split("\n"):
        stripped = line.strip()
        if continued or stripped.startswith("#"):
            continued = stripped.endswith("\\")
            lines.append("")
            continue
        lines.append(line)
    return "\n".join(lines)


def matching(text, start, open_char, close_char):
    """Index just past the bracket matching the one at start."""
    depth = 0
    for i in range(start, len(text)):
        if text[i] == open_char:
            depth += 1
        elif text[i] == close_char:
            depth -= 1
            if depth == 0:
                return i + 1
    raise ValueError("unbalanced %s at %d" % (open_char, start))


def split_params(params):
    parts, depth, current = [], 0, ""
    for char in params:
        if char in "(<[":
            depth += 1
        elif char in ")>]":
            depth -= 1
        if char == "," and depth == 0:
            parts.append(current)
            current = ""
        else:
            current += char
    if current.strip():
        parts.append(current)
    return parts


def param_type(param):
    param = param.split("=")[0].strip()
    param = re.sub(r"\s+", " ", param)
    if param in ("", "void"):
        return None
    param = re.sub(r"^const\s+", "", param)
    # a pointer to an array keeps its declarator without the name: double (*)[3]
    param = re.sub(r"\(\s*\*\s*[A-Za-z_]\w*\s*\)", "(*)", param)
    if param.endswith("]") and "(*)" in param:
        return param
    # drop the parameter name: the last identifier, when something stands before it
    match = re.match(r"^(.*?[\w>\*&\s])\s*\b([A-Za-z_]\w*)\s*(\[\s*\d*\s*\])?$", param)
    if match and match.group(1).strip() and not match.group(1).strip().endswith("::"):
        candidate = match.group(1).strip()
        if candidate not in ("unsigned", "signed", "long", "short"):
            param = candidate
    param = re.sub(r"\s*&+$", "", param).strip()
    param = re.sub(r"\s*\*", "*", param)
    param = re.sub(r"\s+const$", "", param)
    return param


def declarations(body):
    """Top-level declarations of a brace-delimited body: (text before any body, is_function)."""
    items, i, current = [], 0, ""
    while i < len(body):
        char = body[i]
        if char == "{":
            end = matching(body, i, "{", "}")
            if "(" in current:
                items.append(current)
                current = ""
                # a function body; skip an optional ';' after it
                i = end
                continue
            # an aggregate (enum/class body): keep skipping to its ';'
            i = end
            continue
        if char == ";":
            items.append(current)
            current = ""
        elif char == ":" and re.search(r"\b(public|protected|private)\s*$", current):
            items.append(current + ":")
            current = ""
        else:
            current += char
        i += 1
    if current.strip():
        items.append(current)
    return items


def strip_template_head(decl):
    """A member template's declaration without its leading template<...> (however it is spaced)."""
    match = re.match(r"^template\s*<", decl)
    if not match:
        return decl
    return decl[matching(decl, match.end() - 1, "<", ">"):].strip()


def member_id(decl, in_class=False):
    decl = re.sub(r"\s+", " ", decl).strip()
    if in_class:
        decl = strip_template_head(decl)
    if decl.startswith("static_assert"):
        return None
    # a friend function defined in the class (a hidden free operator) is part of the class's API
    if re.match(r"^friend\s+(?!class\b|struct\b)", decl):
        decl = decl[len("friend"):].strip()
    decl = re.sub(r"^(Standard_NODISCARD|Standard_EXPORT|static|inline|virtual|explicit|constexpr|\s)+", "",
                  decl).strip()
    decl = re.sub(r"\b(Standard_NODISCARD|Standard_EXPORT|static|inline|virtual|explicit|constexpr)\b\s*", "",
                  decl).strip()
    if not decl or decl.split(" ")[0] in NOT_MEMBERS or "(" not in decl:
        return None
    # constructor initialiser lists: cut at the ')' closing the parameters
    match = re.search(r"(operator\s*(\(\)|[^\s(]+)|~?[A-Za-z_]\w*)\s*\(", decl)
    # a conversion operator ("operator const T*() const"): its name keeps the type, spaced as a declaration
    conversion = re.search(r"\boperator\s+(?!new\b|delete\b)((?:const\s+)?[A-Za-z_][\w:]*\s*[*&]*)\s*\(", decl)
    if conversion and (not match or conversion.start() <= match.start()):
        match = conversion
        name = "operator " + re.sub(r"\s*([*&])", r"\1", re.sub(r"\s+", " ", conversion.group(1).strip()))
    elif not match:
        return None
    else:
        name = re.sub(r"\s+", "", match.group(1))
    if "::" in decl[: match.start()].split(" ")[-1] if decl[: match.start()] else False:
        return None
    open_at = decl.index("(", match.end() - 1)
    close_at = matching(decl, open_at, "(", ")")
    params = [param_type(p) for p in split_params(decl[open_at + 1: close_at - 1])]
    params = [p for p in params if p]
    tail = decl[close_at:]
    is_const = re.match(r"^\s*const\b", tail) is not None
    if re.search(r"=\s*delete", tail):
        return None
    return "%s(%s)%s" % (name, ", ".join(params), " const" if is_const else "")


def members_of(path):
    text = expand_member_macros(strip_comments_and_directives(open(path, encoding="utf-8").read()))
    owner = os.path.basename(path).rsplit(".", 1)[0]
    ids = []
    # class bodies; a specialisation is named with its arguments (NCollection_Lerp<gp_Trsf>), a nested class
    # after the class around it (NCollection_Array1::Iterator)
    spans = []
    for match in re.finditer(r"\bclass\s+(\w+)\s*(<[^{;()]*>)?\s*(:[^{;]*)?\{", text):
        start = match.end() - 1
        end = matching(text, start, "{", "}")
        name = match.group(1) + re.sub(r"\s+", "", match.group(2) or "")
        outer = [span for span in spans if span[0] < match.start() and match.start() < span[1]]
        if outer:
            name = outer[-1][2] + "::" + name
        spans.append((match.start(), end, name))
        access = "private"
        for decl in declarations(text[start + 1: end - 1]):
            stripped = decl.strip()
            access_match = re.match(r"^(public|protected|private)\s*:$", stripped)
            if access_match:
                access = access_match.group(1)
                continue
            if access != "public":
                continue
            member = member_id(stripped, in_class=True)
            if member and not member.startswith("~"):
                ids.append("%s::%s" % (name, member))
    # free functions at namespace scope, outside class bodies
    rest, last = "", 0
    for begin, end, _ in spans:
        if begin < last:  # a nested class, inside the body just cut out
            continue
        rest += text[last:begin] + ";"
        last = end
    rest += text[last:]
    rest = re.sub(r"\b(TKMATHLITE_NS_BEGIN|TKMATHLITE_NS_END)\b", ";", rest)
    # the functions of namespace TKMathLite (TKMathLite_Batch.hxx) are listed under their header like free ones
    while True:
        match = re.search(r"\bnamespace\s+TKMathLite\s*\{", rest)
        if not match:
            break
        end = matching(rest, match.end() - 1, "{", "}")
        rest = rest[: match.start()] + ";" + rest[match.end(): end - 1] + ";" + rest[end:]
    # the declarations of an extern "C" block are free functions like the others
    rest = re.sub(r'extern\s+"C"\s*\{', ";", rest)
    for decl in declarations(rest):
        stripped = decl.strip()
        if not stripped or "(" not in stripped:
            continue
        head = stripped.split("(")[0]
        if "::" in head:  # out-of-class definition of a member
            continue
        member = member_id(stripped)
        if member:
            ids.append("%s::%s" % (owner, member))
    seen, unique = set(), []
    for member in ids:
        if NOT_API.match(member.split("::", 1)[1]):
            continue
        if member not in seen:
            seen.add(member)
            unique.append(member)
    return unique


def main(argv):
    if len(argv) == 3 and argv[1] == "--all":
        paths = sorted(os.path.join(argv[2], name) for name in os.listdir(argv[2]) if name.endswith((".hxx", ".h")))
    elif len(argv) >= 2 and not argv[1].startswith("-"):
        paths = argv[1:]
    else:
        sys.stderr.write(__doc__)
        return 2
    for path in paths:
        if not os.path.exists(path):
            sys.stderr.write("missing header: %s\n" % path)
            return 1
        for member in members_of(path):
            print(member)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
