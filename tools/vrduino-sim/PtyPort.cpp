// The serial port as a pseudo-terminal: the simulator holds the master side; the slave side's name
// is linked at the path the user gave. A program that opens the link talks to the board; the
// simulator notices when it closes (POLLHUP on the master) and when a program opens it again.
// A program that opens it counts as connected only kOpenSettleMs after the open: the opener sets
// the terminal up first, and node-serialport (the bridge's client) ends that with
// tcflush(TCIOFLUSH), which throws away whatever the board already wrote. A Teensy's Serial
// likewise becomes true only once the computer has set the port up; the sketch holds its start-up
// lines back for up to 2 s of board time until then, so they reach the bridge instead of the
// flush. Board time stands still while the port settles (HostPort::settling), and what the
// opener sends meanwhile is read at once.
// A master whose slave was never opened reports no POLLHUP: until the first program has opened
// and closed the terminal it counts as open, so the settling starts when the simulator starts and
// the start-up lines then wait in the terminal for the first program (the bridge, which opens the
// link as soon as it appears, gets them). Opening and closing the slave once here would make
// "no program" visible from the start, but the sketch would then wait its 2 s for the port and
// start calibrating after the synthetic motion's initial rest.
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "HostPort.h"

namespace {

constexpr int kOpenSettleMs = 300;

class PtyPort : public HostPort {
 public:
  PtyPort(int master, std::string linkPath) : master_(master), linkPath_(std::move(linkPath)) {}

  ~PtyPort() override {
    // Remove the link only if it still points at our terminal.
    char target[256];
    const ssize_t n = readlink(linkPath_.c_str(), target, sizeof(target) - 1);
    if (n > 0) {
      target[n] = '\0';
      if (slaveName() == target) unlink(linkPath_.c_str());
    }
    close(master_);
  }

  std::string slaveName() const {
    const char* name = ptsname(master_);
    return name ? name : "";
  }

  void receive(std::string& in, int64_t timeoutUs) override {
    updateConnection();
    pollfd p{master_, POLLIN, 0};
    int timeoutMs = timeoutUs <= 0 ? 0 : static_cast<int>((timeoutUs + 999) / 1000);
    if (!connected_ && !opening_) {
      // POLLHUP would wake poll at once: just wait.
      if (timeoutUs > 0) usleep(static_cast<useconds_t>(timeoutUs));
      return;
    }
    if (poll(&p, 1, timeoutMs) <= 0) return;
    if (p.revents & POLLIN) {
      char buf[4096];
      const ssize_t n = read(master_, buf, sizeof(buf));
      if (n > 0) in.append(buf, static_cast<size_t>(n));
    }
    if (p.revents & POLLHUP) connected_ = false;
  }

  bool connected() override {
    updateConnection();
    return connected_;
  }

  bool settling() override {
    updateConnection();
    return opening_;
  }

  bool send(const std::string& bytes) override {
    updateConnection();
    if (!connected_) {
      dropped_ += bytes.size();
      return true;
    }
    size_t done = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(50);
    while (done < bytes.size()) {
      const ssize_t n = write(master_, bytes.data() + done, bytes.size() - done);
      if (n > 0) {
        done += static_cast<size_t>(n);
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && errno == EAGAIN && std::chrono::steady_clock::now() < deadline) {
        // The reader is behind: wait a little for room, as the Teensy's USB serial does.
        pollfd p{master_, POLLOUT, 0};
        poll(&p, 1, 5);
        continue;
      }
      break;  // gone or stuck: drop the rest
    }
    dropped_ += bytes.size() - done;
    return true;
  }

  uint64_t droppedBytes() const override { return dropped_; }

 private:
  void updateConnection() {
    pollfd p{master_, 0, 0};
    poll(&p, 1, 0);
    const bool open = (p.revents & POLLHUP) == 0;
    if (!open) {
      // The program closed it: forget what it did not read, so the next one gets only fresh lines.
      if (connected_ || opening_) tcflush(master_, TCIOFLUSH);
      connected_ = opening_ = false;
      return;
    }
    if (connected_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!opening_) {  // a program opened the terminal: let it finish setting it up
      opening_ = true;
      openedAt_ = now;
      setRaw();
    } else if (now - openedAt_ >= std::chrono::milliseconds(kOpenSettleMs)) {
      opening_ = false;
      connected_ = true;
    }
  }

  // Raw mode on the terminal (no echo, no line editing, no CR/LF translation), keeping its speed.
  void setRaw() {
    termios t;
    if (tcgetattr(master_, &t) != 0) return;
    cfmakeraw(&t);
    tcsetattr(master_, TCSANOW, &t);
  }

  int master_;
  std::string linkPath_;
  bool connected_ = false;
  bool opening_ = false;  // opened, and not yet kOpenSettleMs ago (openedAt_)
  std::chrono::steady_clock::time_point openedAt_;
  uint64_t dropped_ = 0;
};

}  // namespace

std::unique_ptr<HostPort> makePtyPort(const std::string& linkPath, std::string& error) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master < 0) {
    error = std::string("posix_openpt failed: ") + strerror(errno);
    return nullptr;
  }
  if (grantpt(master) != 0 || unlockpt(master) != 0) {
    error = std::string("grantpt/unlockpt failed: ") + strerror(errno);
    close(master);
    return nullptr;
  }
  const int flags = fcntl(master, F_GETFL);
  fcntl(master, F_SETFL, flags | O_NONBLOCK);
  termios t;
  if (tcgetattr(master, &t) == 0) {
    cfmakeraw(&t);
    cfsetispeed(&t, B115200);
    cfsetospeed(&t, B115200);
    tcsetattr(master, TCSANOW, &t);
  }
  const char* slave = ptsname(master);
  if (slave == nullptr) {
    error = std::string("ptsname failed: ") + strerror(errno);
    close(master);
    return nullptr;
  }
  struct stat st;
  if (lstat(linkPath.c_str(), &st) == 0) {
    if (!S_ISLNK(st.st_mode)) {
      error = "'" + linkPath + "' exists and is not a symbolic link; not replacing it";
      close(master);
      return nullptr;
    }
    unlink(linkPath.c_str());
  }
  if (symlink(slave, linkPath.c_str()) != 0) {
    error = "cannot create the link '" + linkPath + "' -> " + slave + ": " + strerror(errno);
    close(master);
    return nullptr;
  }
  return std::unique_ptr<HostPort>(new PtyPort(master, linkPath));
}
