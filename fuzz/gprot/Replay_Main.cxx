// Runs the gprot fuzz target over files and directories of inputs without libFuzzer (any compiler): the
// regular test gprot.fuzz_corpus_replay replays the committed corpus and regressions through every property.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* theData, std::size_t theSize);

namespace
{

void runFile(const std::filesystem::path& thePath)
{
  std::ifstream aFile(thePath, std::ios::binary);
  const std::vector<char> aBytes((std::istreambuf_iterator<char>(aFile)), std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(aBytes.data()), aBytes.size());
}

} // namespace

int main(int theArgc, char** theArgv)
{
  long aCount = 0;
  for (int anArg = 1; anArg < theArgc; ++anArg)
  {
    const std::filesystem::path aPath(theArgv[anArg]);
    if (std::filesystem::is_directory(aPath))
    {
      std::vector<std::filesystem::path> aFiles;
      for (const auto& anEntry : std::filesystem::directory_iterator(aPath))
      {
        aFiles.push_back(anEntry.path());
      }
      std::sort(aFiles.begin(), aFiles.end());
      for (const auto& aFile : aFiles)
      {
        runFile(aFile);
        ++aCount;
      }
    }
    else if (std::filesystem::exists(aPath))
    {
      runFile(aPath);
      ++aCount;
    }
    else
    {
      std::fprintf(stderr, "replay: no such file or directory: %s\n", theArgv[anArg]);
      return 2;
    }
  }
  std::printf("gprot fuzz replay: %ld inputs, every property held\n", aCount);
  return aCount > 0 ? 0 : 2;
}
