// gprot: the batch loop, its line reader and the --progress report.
#include "GprotBatch.hxx"

#include <chrono>
#include <cstring>
#include <string>
#include <vector>

namespace gprot
{

namespace
{

//! Lines between two looks at the clock for --progress.
constexpr long long kProgressStride = 8192;

//! Seconds between two --progress reports.
constexpr double kProgressInterval = 1.0;

//! Reads a stream line by line through one fixed buffer: memory does not grow with the input.
class LineReader
{
public:
  enum class Status
  {
    Line,
    TooLong, //!< the line (skipped) is longer than the limit
    End,
    Error
  };

  LineReader(std::FILE* theFile, std::size_t theMaxLength) : myFile(theFile), myBuffer(theMaxLength + 1) {}

  Status next(const char*& theBegin, const char*& theEnd)
  {
    bool isSkipping = false;
    for (;;)
    {
      const char* aData = myBuffer.data();
      if (const void* aNewline = std::memchr(aData + myStart, '\n', myEnd - myStart))
      {
        const std::size_t aLineEnd = static_cast<const char*>(aNewline) - aData;
        theBegin = aData + myStart;
        theEnd = aData + aLineEnd;
        myStart = aLineEnd + 1;
        if (isSkipping)
        {
          return Status::TooLong;
        }
        return Status::Line;
      }
      if (myIsEof)
      {
        if (myStart == myEnd)
        {
          return isSkipping ? Status::TooLong : Status::End;
        }
        theBegin = aData + myStart; // a last line without '\n'
        theEnd = aData + myEnd;
        myStart = myEnd;
        return isSkipping ? Status::TooLong : Status::Line;
      }
      if (myStart > 0)
      {
        std::memmove(myBuffer.data(), aData + myStart, myEnd - myStart);
        myEnd -= myStart;
        myStart = 0;
      }
      if (myEnd == myBuffer.size())
      {
        isSkipping = true; // no '\n' in a full buffer: drop it and look for the end of the line
        myEnd = 0;
      }
      const std::size_t aRead = std::fread(myBuffer.data() + myEnd, 1, myBuffer.size() - myEnd, myFile);
      myEnd += aRead;
      if (aRead == 0)
      {
        if (std::ferror(myFile))
        {
          return Status::Error;
        }
        myIsEof = true;
      }
    }
  }

private:
  std::FILE* myFile;
  std::vector<char> myBuffer;
  std::size_t myStart = 0;
  std::size_t myEnd = 0;
  bool myIsEof = false;
};

//! --progress: lines done and the rate, rewritten in place.
class Progress
{
public:
  Progress(bool theIsOn, std::FILE* theErr) : myIsOn(theIsOn), myErr(theErr), myStart(Clock::now()), myLast(myStart) {}

  void tick(long long theLines)
  {
    if (!myIsOn || theLines % kProgressStride != 0)
    {
      return;
    }
    const Clock::time_point aNow = Clock::now();
    if (std::chrono::duration<double>(aNow - myLast).count() >= kProgressInterval)
    {
      myLast = aNow;
      print(theLines, aNow, '\r');
    }
  }

  void finish(long long theLines)
  {
    if (myIsOn)
    {
      print(theLines, Clock::now(), '\n');
    }
  }

private:
  using Clock = std::chrono::steady_clock;

  void print(long long theLines, Clock::time_point theNow, char theEnd)
  {
    const double aSeconds = std::chrono::duration<double>(theNow - myStart).count();
    const double aRate = aSeconds > 0.0 ? static_cast<double>(theLines) / aSeconds : 0.0;
    std::fprintf(myErr, "gprot: %lld lines, %.0f lines/s, %.1f s%c", theLines, aRate, aSeconds, theEnd);
    std::fflush(myErr);
  }

  bool myIsOn;
  std::FILE* myErr;
  Clock::time_point myStart;
  Clock::time_point myLast;
};

bool writeOut(std::FILE* theOut, const std::string& theText)
{
  return std::fwrite(theText.data(), 1, theText.size(), theOut) == theText.size();
}

} // namespace

int finishOutput(std::FILE* theOut, std::FILE* theErr, int theCode)
{
  if (std::fflush(theOut) != 0 || std::ferror(theOut))
  {
    std::fputs("gprot: error writing standard output\n", theErr);
    return kExitIo;
  }
  return theCode;
}

int runBatch(std::FILE* theIn, std::FILE* theOut, std::FILE* theErr, const Conversion& theConversion,
             const BatchSettings& theSettings)
{
  LineReader aReader(theIn, theSettings.maxLineLength);
  Progress aProgress(theSettings.progress, theErr);
  Record aRecord;
  std::string anOut;
  anOut.reserve(8192);
  if (theSettings.header && !theConversion.output.json)
  {
    formatHeader(anOut, theConversion.output);
    writeOut(theOut, anOut);
  }
  long long aLine = 0;
  long long aBadLines = 0;
  for (;;)
  {
    const char* aBegin = nullptr;
    const char* anEnd = nullptr;
    const LineReader::Status aStatus = aReader.next(aBegin, anEnd);
    if (aStatus == LineReader::Status::End)
    {
      break;
    }
    if (aStatus == LineReader::Status::Error)
    {
      std::fputs("gprot: error reading standard input\n", theErr);
      finishOutput(theOut, theErr, kExitIo);
      return kExitIo;
    }
    ++aLine;
    aProgress.tick(aLine);
    InputError anError;
    RecordStatus aRecordStatus = RecordStatus::Bad;
    if (aStatus == LineReader::Status::TooLong)
    {
      anError.message = "longer than " + std::to_string(theSettings.maxLineLength) + " characters";
    }
    else
    {
      aRecordStatus = convertRecord(aBegin, anEnd, theConversion, aRecord, anError);
    }
    if (aRecordStatus == RecordStatus::Blank)
    {
      continue;
    }
    if (aRecordStatus == RecordStatus::Bad)
    {
      writeOut(theErr, errorMessage(aLine, theConversion.from, anError));
      ++aBadLines;
      if (!theSettings.keepGoing)
      {
        aProgress.finish(aLine);
        return finishOutput(theOut, theErr, kExitBadInput);
      }
      continue;
    }
    anOut.clear();
    formatLine(anOut, aRecord, theConversion.output, aLine);
    if (!writeOut(theOut, anOut))
    {
      break; // reported by finishOutput
    }
  }
  aProgress.finish(aLine);
  if (aBadLines > 0)
  {
    std::fprintf(theErr, "gprot: %lld of %lld lines refused\n", aBadLines, aLine);
    return finishOutput(theOut, theErr, kExitBadInput);
  }
  return finishOutput(theOut, theErr, kExitOk);
}

} // namespace gprot
