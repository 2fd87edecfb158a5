#include "VrduinoOrientationSelfTestRunner.h"

#include "VrduinoOrientationSelfTest.h"

namespace {
// Each self-test line as a "# self-test: " message line, so stream parsers skip it and the Serial
// Plotter adds no series for it (docs/protocol.md, "Messages").
class StreamPrinter : public SelfTestPrinter {
 public:
  explicit StreamPrinter(ByteStream& out) : out_(out) {}
  void line(const char* text) override {
    size_t n = 0;
    while (text[n] != '\0') ++n;
    out_.write("# self-test: ", 13);
    out_.write(text, n);
    out_.write("\n", 1);
  }

 private:
  ByteStream& out_;
};
}  // namespace

void OrientationSelfTestRunner::run(ByteStream& out, uint32_t& passed, uint32_t& total) {
  StreamPrinter printer(out);
  const SelfTestResult r = runOrientationSelfTests(&printer);
  passed = r.passes;
  total = r.total;
}
