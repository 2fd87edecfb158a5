// End-to-end check of the virtual VRduino (ctest vrduino_sim_stream): starts
// `vrduino-sim --stdio --fast`, sends command bytes on its stdin and checks the lines on its stdout
// against docs/protocol.md: the mode acknowledgements, every mode's line format, INFO's sample rate
// (≈ 1000 per simulated second), unit-length QC quaternions, garbage bytes ignored, and `r`
// resetting the estimates. Then SIGTERM must end it cleanly (exit status 0). Also --pty (open, close,
// reopen) and --eeprom (a calibration stored by one run is found by the next).
//
// Usage: sim_stream_check PATH/TO/vrduino-sim WORK_DIR NOISELESS_RECORDING.csv
// The last is test/data/recordings/turn_tilted.csv: its replay must stream without frozen-IMU errors.
// The reset check replays a recording it writes into WORK_DIR: 3 s at rest, then a steady turn about
// the up axis at 30 °/s, so the gyro-only estimate QG moves away from the identity at a known rate
// and only a reset brings it back.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "HostQuaternion.h"

namespace {

int failures = 0;

void fail(const std::string& what) {
  std::fprintf(stderr, "FAIL: %s\n", what.c_str());
  ++failures;
}

void note(const std::string& what) { std::fprintf(stderr, "  %s\n", what.c_str()); }

// The simulator as a child process with its stdin and stdout on pipes.
class SimProcess {
 public:
  SimProcess(const std::string& exe, const std::vector<std::string>& args) {
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) {
      std::perror("pipe");
      std::exit(2);
    }
    // A small pipe keeps the simulator close to what the checker has read (it blocks on a full
    // pipe), so commands take effect soon after the lines that prompted them.
    fcntl(out[1], F_SETPIPE_SZ, 4096);
    pid_ = fork();
    if (pid_ < 0) {
      std::perror("fork");
      std::exit(2);
    }
    if (pid_ == 0) {
      dup2(in[0], STDIN_FILENO);
      dup2(out[1], STDOUT_FILENO);
      close(in[0]);
      close(in[1]);
      close(out[0]);
      close(out[1]);
      std::vector<char*> argv;
      argv.push_back(const_cast<char*>(exe.c_str()));
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(exe.c_str(), argv.data());
      std::perror("execv");
      _exit(127);
    }
    close(in[0]);
    close(out[1]);
    toSim_ = in[1];
    fromSim_ = out[0];
  }

  ~SimProcess() { stop(); }

  void send(const std::string& bytes) {
    if (write(toSim_, bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size())) fail("cannot write to the simulator");
  }

  // The next line without '\n'; false on EOF or after timeoutS of wall time.
  bool readLine(std::string& line, double timeoutS = 30.0) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutS);
    for (;;) {
      const size_t nl = buffer_.find('\n');
      if (nl != std::string::npos) {
        line = buffer_.substr(0, nl);
        buffer_.erase(0, nl + 1);
        ++lines_;
        return true;
      }
      const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0) return false;
      pollfd p{fromSim_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left * 1000) + 1) <= 0) continue;
      char buf[4096];
      const ssize_t n = read(fromSim_, buf, sizeof(buf));
      if (n <= 0) return false;
      buffer_.append(buf, static_cast<size_t>(n));
    }
  }

  // SIGTERM, then the exit status (-1 if it did not end within 10 s).
  int stop() {
    if (pid_ <= 0) return status_;
    kill(pid_, SIGTERM);
    close(fromSim_);  // so a simulator blocked on a full pipe sees EPIPE and ends too
    close(toSim_);
    int st = 0;
    for (int i = 0; i < 1000; ++i) {
      if (waitpid(pid_, &st, WNOHANG) == pid_) {
        status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
        pid_ = 0;
        return status_;
      }
      usleep(10000);
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, &st, 0);
    pid_ = 0;
    status_ = -1;
    return status_;
  }

  long lines() const { return lines_; }

 private:
  pid_t pid_ = 0;
  int toSim_ = -1, fromSim_ = -1;
  std::string buffer_;
  long lines_ = 0;
  int status_ = -1;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string tok;
  while (in >> tok) out.push_back(tok);
  return out;
}

bool number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}

// "TAG v1 v2 ..." with exactly n numbers, separated by single spaces.
bool numbersAfter(const std::string& line, const std::string& tag, size_t n, std::vector<double>& v) {
  const std::vector<std::string> t = split(line);
  if (t.size() != n + 1 || t[0] != tag) return false;
  std::string rebuilt = t[0];
  for (size_t i = 1; i < t.size(); ++i) rebuilt += " " + t[i];
  if (rebuilt != line) return false;  // one space between fields, no trailing blanks or CR
  v.clear();
  for (size_t i = 1; i < t.size(); ++i) {
    double x;
    if (!number(t[i], x)) return false;
    v.push_back(x);
  }
  return true;
}

// Reads until the acknowledgement "# mode: N NAME"; the lines before it are from the old mode.
bool awaitAck(SimProcess& sim, int mode, const std::string& name) {
  const std::string ack = "# mode: " + std::to_string(mode) + " " + name;
  std::string line;
  for (int i = 0; i < 20000; ++i) {
    if (!sim.readLine(line)) break;
    if (line == ack) return true;
  }
  fail("no acknowledgement '" + ack + "'");
  return false;
}

// The next stream line (skipping '#' lines).
bool dataLine(SimProcess& sim, std::string& line) {
  while (sim.readLine(line)) {
    if (line.rfind("# ", 0) == 0) {
      if (line.rfind("# ERROR", 0) == 0) fail("error line from the board: " + line);
      continue;
    }
    return true;
  }
  fail("the stream ended");
  return false;
}

double quatAngleDeg(const std::vector<double>& q) { return hostmath::angleDeg(hostmath::Quatd{q[0], q[1], q[2], q[3]}); }

void checkModes(const std::string& exe) {
  std::fprintf(stderr, "-- synthetic motion, --fast: every mode's lines\n");
  SimProcess sim(exe, {"--stdio", "--fast", "--quiet", "--duration", "120", "--seed", "3"});
  std::string line;
  std::vector<double> v;

  // Garbage and line endings first: ignored without side effects (no mode change, no ack).
  sim.send("\r\nxyzZ\x01\xff");
  sim.send("0");
  if (!awaitAck(sim, 0, "INFO")) return;
  // INFO: a block of six lines once a second; check two blocks (the first may cover a partial second).
  for (int block = 0; block < 2; ++block) {
    if (!dataLine(sim, line)) return;
    if (!numbersAfter(line, "nReads/sec:", 1, v) || v[0] != std::floor(v[0])) {
      fail("INFO line 1 is not 'nReads/sec: N': '" + line + "'");
      return;
    }
    const double rate = v[0];
    const char* tags[4] = {"GYR_BIAS:", "GYR_VAR:", "ACC_BIAS:", "ACC_VAR:"};
    for (const char* tag : tags) {
      if (!dataLine(sim, line)) return;
      if (!numbersAfter(line, tag, 3, v)) fail(std::string("expected '") + tag + " x y z', got '" + line + "'");
    }
    // The magnetometer (the virtual board has its AK8963): "MAG: uncalibrated NORM DIP".
    if (!dataLine(sim, line)) return;
    const std::string magTag = "MAG: uncalibrated";
    if (line.compare(0, magTag.size(), magTag) != 0 || !numbersAfter("MAG: " + line.substr(magTag.size() + 1), "MAG:", 2, v) ||
        !(v[0] > 20 && v[0] < 200) || !(v[1] > -90 && v[1] <= 90)) {
      fail("INFO line 6 is not 'MAG: uncalibrated NORM DIP' with a plausible field: '" + line + "'");
    } else if (block == 1) {
      note(line);
    }
    if (block == 1) {
      note("nReads/sec: " + std::to_string(static_cast<long>(rate)));
      if (rate < 950 || rate > 1050) fail("nReads/sec is " + std::to_string(rate) + ", expected about 1000 (the IMU's 1 kHz)");
    }
  }

  sim.send("5");
  if (!awaitAck(sim, 5, "QC")) return;
  double worst = 0;
  for (int i = 0; i < 300; ++i) {
    if (!dataLine(sim, line)) return;
    if (!numbersAfter(line, "QC", 4, v)) {
      fail("expected 'QC w x y z', got '" + line + "'");
      return;
    }
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
    worst = std::fmax(worst, std::fabs(n - 1.0));
  }
  note("QC: largest | |q| - 1 | over 300 lines: " + std::to_string(worst));
  // Four components rounded to 3 decimals move the norm by at most 0.001.
  if (worst > 0.0015) fail("QC quaternions are not unit length (|q| off by " + std::to_string(worst) + ")");

  sim.send("1");
  if (!awaitAck(sim, 1, "FLAT")) return;
  for (int i = 0; i < 50; ++i) {
    if (!dataLine(sim, line)) return;
    const std::vector<std::string> t = split(line);
    double a;
    const bool ok = t.size() == 4 && t[0] == "FLAT" && t[1].rfind("gyr:", 0) == 0 && t[2].rfind("acc:", 0) == 0 &&
                    t[3].rfind("comp:", 0) == 0 && number(t[1].substr(4), a) && number(t[2].substr(4), a) &&
                    number(t[3].substr(5), a);
    if (!ok) {
      fail("expected 'FLAT gyr:G acc:A comp:C', got '" + line + "'");
      return;
    }
  }

  sim.send("2");
  if (!awaitAck(sim, 2, "THREED")) return;
  int seen[4] = {0, 0, 0, 0};
  for (int i = 0; i < 200; ++i) {
    if (!dataLine(sim, line)) return;
    if (numbersAfter(line, "QG", 4, v)) ++seen[0];
    else if (numbersAfter(line, "EA", 3, v)) ++seen[1];
    else if (numbersAfter(line, "QC", 4, v)) ++seen[2];
    else if (numbersAfter(line, "QH", 4, v)) ++seen[3];
    else {
      fail("unexpected THREED line '" + line + "'");
      return;
    }
  }
  if (!seen[0] || !seen[1] || !seen[2] || !seen[3]) fail("THREED did not send all of QG, EA, QC, QH");

  sim.send("3");
  if (!awaitAck(sim, 3, "GYR")) return;
  for (int i = 0; i < 50; ++i) {
    if (!dataLine(sim, line)) return;
    if (!numbersAfter(line, "GYR:", 3, v)) {
      fail("expected 'GYR: x y z', got '" + line + "'");
      return;
    }
  }

  sim.send("4");
  if (!awaitAck(sim, 4, "ACC")) return;
  double sum = 0;
  for (int i = 0; i < 50; ++i) {
    if (!dataLine(sim, line)) return;
    if (!numbersAfter(line, "ACC:", 3, v)) {
      fail("expected 'ACC: x y z', got '" + line + "'");
      return;
    }
    sum += std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  }
  const double meanG = sum / 50;
  note("ACC: mean |a| = " + std::to_string(meanG) + " m/s^2");
  if (meanG < 7.0 || meanG > 12.5) fail("ACC magnitude " + std::to_string(meanG) + " is far from gravity");

  sim.send("6");
  if (!awaitAck(sim, 6, "RAW")) return;
  double prevT = -1;
  for (int i = 0; i < 200; ++i) {
    if (!dataLine(sim, line)) return;
    // The virtual board has its magnetometer: the field follows the accelerometer, µT.
    if (!numbersAfter(line, "RAW", 10, v)) {
      fail("expected 'RAW t gx gy gz ax ay az mx my mz', got '" + line + "'");
      return;
    }
    const double fieldUt = std::sqrt(v[7] * v[7] + v[8] * v[8] + v[9] * v[9]);
    if (!(fieldUt > 20 && fieldUt < 200)) {
      fail("RAW magnetometer field of " + std::to_string(fieldUt) + " uT is implausible: '" + line + "'");
      return;
    }
    if (prevT >= 0) {
      const double dt = v[0] - prevT;
      if (dt < 500 || dt > 1500) {
        fail("RAW sample times are not 1 ms apart: " + std::to_string(dt) + " us");
        return;
      }
    }
    prevT = v[0];
  }

  const int status = sim.stop();
  if (status != 0) fail("vrduino-sim did not exit cleanly on SIGTERM (status " + std::to_string(status) + ")");
}

// 3 s at rest (gravity along +y), then a steady turn of 30 °/s about +y, at 200 Hz for 60 s, with
// a little deterministic noise (an IMU driver rightly treats identical samples as a frozen chip).
std::string writeTurnRecording(const std::string& dir) {
  const std::string path = dir + "/steady-turn.csv";
  std::ofstream f(path);
  f << "# steady turn for the vrduino-sim reset check; sample rate 200 Hz\n";
  f << "t_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2\n";
  uint32_t state = 12345;
  auto noise = [&state](double amplitude) {  // uniform in [-amplitude, amplitude]
    state = state * 1664525u + 1013904223u;
    return amplitude * (static_cast<double>(state >> 8) / 8388608.0 - 1.0);
  };
  for (int i = 0; i < 60 * 200; ++i) {
    const double t = i / 200.0;
    const double rate = t < 3.0 ? 0.0 : 30.0;
    char row[200];
    std::snprintf(row, sizeof(row), "%.6f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", t, noise(0.1), rate + noise(0.1),
                  noise(0.1), noise(0.02), 9.80665 + noise(0.02), noise(0.02));
    f << row;
  }
  return f ? path : "";
}

void checkReset(const std::string& exe, const std::string& dir) {
  std::fprintf(stderr, "-- replayed steady turn, --fast: 'r' resets the estimates\n");
  const std::string csv = writeTurnRecording(dir);
  if (csv.empty()) {
    fail("cannot write the test recording into " + dir);
    return;
  }
  SimProcess sim(exe, {"--stdio", "--fast", "--quiet", "--duration", "120", "--replay", csv});
  std::string line;
  std::vector<double> v;
  sim.send("2");
  if (!awaitAck(sim, 2, "THREED")) return;
  // Wait until the gyro-only estimate has turned 60°..120° (2..4 s into the turn).
  double angle = 0;
  for (int i = 0; i < 200000 && !(angle > 60 && angle < 120); ++i) {
    if (!dataLine(sim, line)) return;
    if (numbersAfter(line, "QG", 4, v)) angle = quatAngleDeg(v);
  }
  if (!(angle > 60 && angle < 120)) {
    fail("QG never turned to 60..120 degrees under a steady 30 deg/s turn");
    return;
  }
  note("QG before 'r': " + std::to_string(angle) + " deg");
  sim.send("r");
  // Within the next 1.5 simulated seconds of lines (QG grows by 45° in that time without a reset,
  // it would take 8 s to come back near the identity), QG must come back near the identity.
  double smallest = 360;
  for (int i = 0; i < 4 * 150 && smallest >= 3.0; ++i) {
    if (!dataLine(sim, line)) return;
    if (numbersAfter(line, "QG", 4, v)) smallest = std::fmin(smallest, quatAngleDeg(v));
  }
  note("QG after 'r': " + std::to_string(smallest) + " deg");
  if (smallest >= 3.0) fail("'r' did not reset QG to the identity");
  sim.stop();
}

// A recording without sensor noise (the repository's turn_tilted.csv: 1 s at rest, then a steady
// 30 °/s turn, bit-identical values for seconds) must stream what it replays: no '# ERROR' (frozen
// IMU) lines, GYR lines at the stream rate, and the turn's rate in them.
void checkNoiselessReplay(const std::string& exe, const std::string& recording) {
  std::fprintf(stderr, "-- --replay of a recording without noise (%s): streams, no frozen-IMU errors\n", recording.c_str());
  SimProcess sim(exe, {"--stdio", "--fast", "--quiet", "--duration", "10", "--replay", recording});
  sim.send("3");
  std::string line;
  std::vector<double> v;
  int errors = 0, gyrLines = 0;
  double largest = 0;
  while (sim.readLine(line)) {
    if (line.rfind("# ERROR", 0) == 0) {
      if (errors == 0) note("first error: " + line);
      ++errors;
    } else if (numbersAfter(line, "GYR:", 3, v)) {
      ++gyrLines;
      largest = std::fmax(largest, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    }
  }
  note("noiseless replay: " + std::to_string(gyrLines) + " GYR lines in 10 simulated s, " + std::to_string(errors) +
       " error lines, largest rate " + std::to_string(largest) + " deg/s");
  if (errors != 0) fail("the replay of a noiseless recording gave '# ERROR' lines");
  if (gyrLines < 900) fail("the replay of a noiseless recording streamed " + std::to_string(gyrLines) + " GYR lines, expected about 1000");
  if (!(largest > 29.0 && largest < 31.0)) fail("the replayed 30 deg/s turn shows as " + std::to_string(largest) + " deg/s");
  if (sim.stop() != 0) fail("vrduino-sim --replay did not end cleanly");
}

// Reads from an open pty until a line equal to want (or one starting with want when prefix).
bool ptyAwait(int fd, const std::string& want, bool prefix, double timeoutS, std::string& buffer) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutS);
  while (std::chrono::steady_clock::now() < deadline) {
    size_t nl;
    while ((nl = buffer.find('\n')) != std::string::npos) {
      const std::string line = buffer.substr(0, nl);
      buffer.erase(0, nl + 1);
      if (prefix ? line.rfind(want, 0) == 0 : line == want) return true;
    }
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;
    char buf[4096];
    const ssize_t n = read(fd, buf, sizeof(buf));
    if (n > 0) buffer.append(buf, static_cast<size_t>(n));
  }
  return false;
}

void checkPty(const std::string& exe, const std::string& dir) {
  std::fprintf(stderr, "-- --pty: open, close, reopen, commands, link removed at exit\n");
  const std::string link = dir + "/vrduino-pty";
  unlink(link.c_str());
  SimProcess sim(exe, {"--pty", link, "--speed", "5", "--quiet", "--duration", "600"});
  for (int i = 0; i < 500 && access(link.c_str(), F_OK) != 0; ++i) usleep(10000);
  if (access(link.c_str(), F_OK) != 0) {
    fail("no pty link at " + link);
    return;
  }
  for (int round = 0; round < 2; ++round) {
    const int fd = open(link.c_str(), O_RDWR | O_NOCTTY);
    if (fd < 0) {
      fail("cannot open the pty link: " + std::string(std::strerror(errno)));
      return;
    }
    std::string buffer;
    const char* cmd = round == 0 ? "5" : "3";
    const char* ack = round == 0 ? "# mode: 5 QC" : "# mode: 3 GYR";
    const char* tag = round == 0 ? "QC " : "GYR: ";
    if (write(fd, cmd, 1) != 1) fail("cannot write to the pty");
    if (!ptyAwait(fd, ack, false, 30, buffer)) fail(std::string("no '") + ack + "' over the pty (round " + std::to_string(round + 1) + ")");
    else if (!ptyAwait(fd, tag, true, 10, buffer)) fail(std::string("no '") + tag + "' lines over the pty");
    close(fd);
    usleep(200000);  // the board keeps running while nobody has the port open
  }
  const int status = sim.stop();
  if (status != 0) fail("vrduino-sim --pty did not exit cleanly on SIGTERM (status " + std::to_string(status) + ")");
  struct stat st;
  if (lstat(link.c_str(), &st) == 0) fail("the pty link was not removed at exit");
}

// The '#' lines of a run of `seconds` simulated seconds with the EEPROM in path.
std::vector<std::string> messagesOfRun(const std::string& exe, const std::string& path, const char* seconds) {
  SimProcess sim(exe, {"--stdio", "--fast", "--quiet", "--duration", seconds, "--eeprom", path});
  std::vector<std::string> messages;
  std::string line;
  while (sim.readLine(line)) {
    if (line.rfind("# ", 0) == 0) messages.push_back(line);
  }
  const int status = sim.stop();
  if (status != 0) fail("vrduino-sim --duration did not end with status 0 (status " + std::to_string(status) + ")");
  return messages;
}

void checkEeprom(const std::string& exe, const std::string& dir) {
  std::fprintf(stderr, "-- --eeprom: the calibration stored by one run is found by the next\n");
  const std::string path = dir + "/eeprom-check.bin";
  unlink(path.c_str());
  const std::vector<std::string> first = messagesOfRun(exe, path, "3");
  std::ifstream f(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (bytes.size() != 2048) {
    fail("the EEPROM file has " + std::to_string(bytes.size()) + " bytes, expected 2048");
    return;
  }
  if (bytes.find_first_not_of('\xff') == std::string::npos) fail("the sketch stored nothing in the EEPROM file");
  const std::vector<std::string> second = messagesOfRun(exe, path, "3");
  bool loaded = false;
  for (const std::string& m : second) {
    bool inFirst = false;
    for (const std::string& n : first) inFirst = inFirst || n == m;
    if (!inFirst && m.find("EEPROM") != std::string::npos) {
      note("second run: " + m);
      loaded = true;
    }
  }
  if (!loaded) fail("the second run did not report the calibration found in the EEPROM file");
  unlink(path.c_str());
}

// The sketch's handling of a missing IMU and of a stuck bus, through the real Wire adapter.
void checkImuFaults(const std::string& exe) {
  std::fprintf(stderr, "-- --imu absent / stuck: error lines and retries, bus clearing\n");
  {
    SimProcess sim(exe, {"--stdio", "--fast", "--quiet", "--duration", "5", "--imu", "absent"});
    std::string line;
    int errors = 0, data = 0;
    while (sim.readLine(line)) {
      if (line.rfind("# ERROR", 0) == 0) ++errors;
      else if (line.rfind("# ", 0) != 0) ++data;
    }
    note("absent IMU: " + std::to_string(errors) + " error lines, " + std::to_string(data) + " data lines in 5 s");
    if (errors < 2) fail("a missing IMU did not give repeated '# ERROR' lines (retries)");
    if (data > 0) fail("a missing IMU still produced data lines");
    if (sim.stop() != 0) fail("vrduino-sim --imu absent did not end cleanly");
  }
  {
    SimProcess sim(exe, {"--stdio", "--fast", "--quiet", "--duration", "5", "--imu", "stuck"});
    std::string line;
    std::vector<double> v;
    double rate = 0;
    while (sim.readLine(line)) {
      if (numbersAfter(line, "nReads/sec:", 1, v)) rate = v[0];
    }
    note("stuck bus at start: last nReads/sec " + std::to_string(static_cast<long>(rate)));
    if (rate < 950) fail("after a stuck bus at start the filter rate is " + std::to_string(rate) + ", not about 1000");
    if (sim.stop() != 0) fail("vrduino-sim --imu stuck did not end cleanly");
  }
}

// The AK8963: a missing one is told once and 6D goes on; a scripted magnet changes the field INFO
// shows; bad disturbance options are refused with exit status 2.
void checkMagnetometer(const std::string& exe) {
  std::fprintf(stderr, "-- --mag absent, --magnet, --steel-desk: the magnetometer of the virtual board\n");
  {
    SimProcess sim(exe, {"--stdio", "--fast", "--quiet", "--duration", "4", "--mag", "absent"});
    std::string line;
    std::vector<double> v;
    int notices = 0, errors = 0, none = 0;
    double rate = 0;
    while (sim.readLine(line)) {
      if (line.rfind("# magnetometer: ", 0) == 0) {
        ++notices;
        if (line.find("(6D)") == std::string::npos) fail("the missing-magnetometer notice does not say 6D: '" + line + "'");
      }
      if (line.rfind("# ERROR", 0) == 0) ++errors;
      if (line == "MAG: none") ++none;
      if (numbersAfter(line, "nReads/sec:", 1, v)) rate = v[0];
    }
    note("absent magnetometer: " + std::to_string(notices) + " notice, " + std::to_string(none) + " 'MAG: none' lines, nReads/sec " +
         std::to_string(static_cast<long>(rate)));
    if (notices != 1) fail("a missing magnetometer gave " + std::to_string(notices) + " '# magnetometer:' lines, expected 1");
    if (errors != 0) fail("a missing magnetometer gave '# ERROR' lines (the IMU works)");
    if (none < 2) fail("INFO does not say 'MAG: none' without a magnetometer");
    if (rate < 950) fail("without its magnetometer the filter rate is " + std::to_string(rate));
    if (sim.stop() != 0) fail("vrduino-sim --mag absent did not end cleanly");
  }
  {
    // An ideal board at rest; a 0.1 A·m² magnet comes to 5 cm from 2 s to 6 s, stays until 12 s.
    SimProcess sim(exe, {"--stdio", "--fast", "--quiet", "--duration", "10", "--motion", "rest", "--mag-ideal", "--magnet", "2,5"});
    std::string line;
    std::vector<double> norms;
    while (sim.readLine(line)) {
      const std::string tag = "MAG: uncalibrated ";
      if (line.rfind(tag, 0) == 0) norms.push_back(std::strtod(line.c_str() + tag.size(), nullptr));
    }
    if (norms.size() < 8) {
      fail("expected a MAG line a second, got " + std::to_string(norms.size()));
    } else {
      note("magnet approach: |B| " + std::to_string(norms[0]) + " uT at 1 s, " + std::to_string(norms.back()) + " uT at the end");
      if (std::fabs(norms[0] - 50.0) > 1.0) fail("the undisturbed field is " + std::to_string(norms[0]) + " uT, not 50");
      if (std::fabs(norms.back() - 50.0) < 20.0) fail("the magnet at 5 cm hardly changed the field: " + std::to_string(norms.back()) + " uT");
    }
    if (sim.stop() != 0) fail("vrduino-sim --magnet did not end cleanly");
  }
  for (const char* bad : {"--magnet x", "--magnet 1,0.5", "--magnet 1,5,0", "--steel-desk -1", "--steel-desk 1,2,3,4", "--mag broken"}) {
    const std::string cmd = "'" + exe + "' --fast --duration 1 " + bad + " >/dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 2) fail(std::string("vrduino-sim ") + bad + " did not exit with status 2");
  }
  const std::string help = "'" + exe + "' --help | grep -q -- '--steel-desk START'";
  if (std::system(help.c_str()) != 0) fail("--help does not describe --steel-desk");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: sim_stream_check PATH/TO/vrduino-sim WORK_DIR NOISELESS_RECORDING.csv\n");
    return 2;
  }
  signal(SIGPIPE, SIG_IGN);
  checkModes(argv[1]);
  checkReset(argv[1], argv[2]);
  checkNoiselessReplay(argv[1], argv[3]);
  checkPty(argv[1], argv[2]);
  checkEeprom(argv[1], argv[2]);
  checkImuFaults(argv[1]);
  checkMagnetometer(argv[1]);
  if (failures) {
    std::fprintf(stderr, "%d check(s) failed\n", failures);
    return 1;
  }
  std::fprintf(stderr, "all vrduino-sim stream checks passed\n");
  return 0;
}
