// The serial port over stdin/stdout: command bytes in, the board's lines out (blocking, so a slow
// reader slows the simulation down instead of losing lines).
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>

#include "HostPort.h"

namespace {

class StdioPort : public HostPort {
 public:
  // On a terminal, every key is sent at once (no Enter needed, no echo); Ctrl-C still stops.
  StdioPort() {
    if (isatty(STDIN_FILENO) && tcgetattr(STDIN_FILENO, &saved_) == 0) {
      termios t = saved_;
      t.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
      t.c_cc[VMIN] = 1;
      t.c_cc[VTIME] = 0;
      restore_ = tcsetattr(STDIN_FILENO, TCSANOW, &t) == 0;
    }
  }
  ~StdioPort() override {
    if (restore_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
  }

  void receive(std::string& in, int64_t timeoutUs) override {
    if (inputClosed_) {
      if (timeoutUs > 0) usleep(static_cast<useconds_t>(timeoutUs));
      return;
    }
    pollfd p{STDIN_FILENO, POLLIN, 0};
    const int timeoutMs = timeoutUs <= 0 ? 0 : static_cast<int>((timeoutUs + 999) / 1000);
    const int r = poll(&p, 1, timeoutMs);
    if (r <= 0) return;
    if (p.revents & (POLLIN | POLLHUP | POLLERR)) {
      char buf[4096];
      const ssize_t n = read(STDIN_FILENO, buf, sizeof(buf));
      if (n > 0) in.append(buf, static_cast<size_t>(n));
      else if (n == 0 || (errno != EINTR && errno != EAGAIN)) inputClosed_ = true;  // EOF: keep running
    }
  }

  bool connected() override { return true; }

  bool send(const std::string& bytes) override {
    size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = write(STDOUT_FILENO, bytes.data() + done, bytes.size() - done);
      if (n > 0) {
        done += static_cast<size_t>(n);
      } else if (n < 0 && errno == EINTR) {
        continue;
      } else {
        return false;  // EPIPE: the reader is gone
      }
    }
    return true;
  }

  uint64_t droppedBytes() const override { return 0; }

 private:
  bool inputClosed_ = false;
  termios saved_{};
  bool restore_ = false;
};

}  // namespace

std::unique_ptr<HostPort> makeStdioPort() { return std::unique_ptr<HostPort>(new StdioPort()); }
