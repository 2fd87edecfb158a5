// libFuzzer target: the recording CSV reader (host/recording) on any bytes. A file is either read,
// and then every documented guarantee holds (finite values within float range outside the truth
// and magcal columns, truth a unit quaternion or all-NaN, magcal within float range or NaN, time
// not going backwards), or refused with a RecordingError
// naming the file. The same bytes through the file reader (readRecording: blocks of 64 KiB, a line
// limit) and the in-memory parser (parseRecording) must give the same result or the same message.
#include <unistd.h>

#include <cfloat>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "FuzzCheck.h"
#include "RecordingFile.h"

namespace {

// The file the reader reads: one per process, removed at exit.
struct TempFile {
  std::string path;
  TempFile() {
    const char* dir = std::getenv("TMPDIR");
    path = std::string(dir ? dir : "/tmp") + "/vrduino-fuzz-recording-" + std::to_string(getpid()) + ".csv";
  }
  ~TempFile() { std::remove(path.c_str()); }
};

const std::string& tempFile() {
  static TempFile file;
  return file.path;
}

void checkRecording(const vrrec::Recording& r) {
  FUZZ_CHECK(!r.samples.empty(), "a recording without samples was accepted");
  double lastT = -INFINITY;
  for (const vrrec::RecordingSample& s : r.samples) {
    FUZZ_CHECK(std::isfinite(s.t) && s.t >= lastT, "t %g after %g", s.t, lastT);
    lastT = s.t;
    for (int i = 0; i < 3; ++i) {
      for (double v : {s.gyr[i], s.acc[i], s.mag[i]})
        FUZZ_CHECK(std::isfinite(v) && std::fabs(v) <= FLT_MAX, "value %g", v);
      // The calibrated field: a float-range number, or nan (none in use); always nan without its columns.
      const double c = s.magCal[i];
      FUZZ_CHECK(std::isnan(c) || (std::isfinite(c) && std::fabs(c) <= FLT_MAX), "magcal %g", c);
      FUZZ_CHECK(r.hasMagCal || std::isnan(c), "magcal value without magcal columns");
    }
    const bool unknown = std::isnan(s.truth[0]);
    double n2 = 0.0;
    for (double c : s.truth) {
      FUZZ_CHECK(std::isnan(c) == unknown, "truth partly nan");
      n2 += c * c;
    }
    if (!unknown) FUZZ_CHECK(std::fabs(std::sqrt(n2) - 1.0) <= 0.1 + 1e-9, "truth length %g", std::sqrt(n2));
    FUZZ_CHECK(r.hasTruth || unknown, "truth without truth columns");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string memoryResult, fileResult;
  try {
    const vrrec::Recording r = vrrec::parseRecording(text, "fuzz.csv");
    checkRecording(r);
    memoryResult = "ok " + std::to_string(r.samples.size()) + " " + std::to_string(r.comments.size());
  } catch (const vrrec::RecordingError& e) {
    FUZZ_CHECK(std::string(e.what()).rfind("fuzz.csv", 0) == 0, "message without the file name: %s", e.what());
    FUZZ_CHECK(e.message().find('\0') == std::string::npos, "NUL inside the message");
    memoryResult = std::string("error ") + e.what();
  }
  const std::string path = tempFile();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  FUZZ_CHECK(f != nullptr, "cannot write %s", path.c_str());
  FUZZ_CHECK(std::fwrite(data, 1, size, f) == size, "short write");
  std::fclose(f);
  try {
    const vrrec::Recording r = vrrec::readRecording(path);
    checkRecording(r);
    fileResult = "ok " + std::to_string(r.samples.size()) + " " + std::to_string(r.comments.size());
  } catch (const vrrec::RecordingError& e) {
    std::string what = e.what();
    if (what.rfind(path, 0) == 0) what = "fuzz.csv" + what.substr(path.size());
    fileResult = "error " + what;
  }
  FUZZ_CHECK(memoryResult == fileResult, "file reader and parser differ:\n  %s\n  %s", fileResult.c_str(),
             memoryResult.c_str());
  return 0;
}
