// gprot: batch mode, one rotation per input line to one output line, streamed in constant memory.
#ifndef Gprot_Batch_hxx
#define Gprot_Batch_hxx

#include "GprotRecord.hxx"

#include <cstddef>
#include <cstdio>

namespace gprot
{

//! Exit codes (documented in gprot(1), EXIT STATUS).
enum ExitCode
{
  kExitOk = 0,       //!< every rotation converted
  kExitBadInput = 1, //!< a rotation could not be read or is not a rotation
  kExitUsage = 2,    //!< the command line is wrong
  kExitIo = 3        //!< reading standard input or writing standard output failed
};

//! Input lines longer than this are refused (constant memory whatever the input).
constexpr std::size_t kMaxLineLength = 65535;

//! The batch-only options.
struct BatchSettings
{
  bool header = false;                        //!< text output: first a '#' line naming the columns
  bool keepGoing = false;                     //!< report a bad line, skip it and go on (exit 1 at the end)
  bool progress = false;                      //!< lines and lines per second on theErr, once a second
  std::size_t maxLineLength = kMaxLineLength; //!< longer lines are refused
};

//! Converts theIn line by line to theOut, messages to theErr, and returns the exit code. Each output line
//! is written whole; a bad line writes nothing to theOut and, without keepGoing, ends the run (kExitBadInput).
int runBatch(std::FILE* theIn, std::FILE* theOut, std::FILE* theErr, const Conversion& theConversion,
             const BatchSettings& theSettings);

//! Flushes theOut; kExitIo (reported on theErr) when writing failed, else theCode.
int finishOutput(std::FILE* theOut, std::FILE* theErr, int theCode);

} // namespace gprot

#endif
