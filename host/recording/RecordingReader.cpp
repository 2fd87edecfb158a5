// The strict CSV reader of RecordingFile.h: a file is read line by line through a fixed buffer.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cerrno>
#include <cfloat>
#include <fstream>
#include <sstream>

#include "RecordingFile.h"

namespace vrrec {

RecordingError::RecordingError(const std::string& file, std::size_t line, std::size_t column,
                               const std::string& message)
    : std::runtime_error(line == 0 ? file + ": " + message
                                   : file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message),
      file_(file),
      line_(line),
      column_(column),
      message_(message) {}

std::string Recording::name() const {
  if (path.empty()) return "recording";
  std::string n = path;
  const std::size_t slash = n.find_last_of('/');
  if (slash != std::string::npos) n = n.substr(slash + 1);
  if (n.size() > 4 && n.compare(n.size() - 4, 4, ".csv") == 0) n.resize(n.size() - 4);
  return n;
}

double Recording::sampleRateHz() const {
  if (!comments.empty()) {
    const std::string& c = comments.front();
    const std::size_t at = c.find("sample rate");
    if (at != std::string::npos) {
      const char* p = c.c_str() + at + std::strlen("sample rate");
      while (*p == ' ' || *p == ':' || *p == '=') ++p;
      char* end = nullptr;
      const double hz = std::strtod(p, &end);
      if (end != p && std::isfinite(hz) && hz > 0.0) return hz;
    }
  }
  if (samples.size() >= 2) {
    const double span = samples.back().t - samples.front().t;
    if (span > 0.0) return static_cast<double>(samples.size() - 1) / span;
  }
  return 0.0;
}

namespace {

// Where each value of a row goes.
enum class Slot { kIgnored, kTime, kGyr, kAcc, kMag, kTruth, kScored, kMagCal };

struct Column {
  std::string name;
  Slot slot = Slot::kIgnored;
  int axis = 0;
};

struct Field {
  const char* begin;
  const char* end;
  std::size_t column;  // 1-based character position in the line
};

void classify(Column& c) {
  static const struct {
    const char* name;
    Slot slot;
    int axis;
  } kKnown[] = {
      {"t_s", Slot::kTime, 0},         {"gyr_x_dps", Slot::kGyr, 0},    {"gyr_y_dps", Slot::kGyr, 1},
      {"gyr_z_dps", Slot::kGyr, 2},    {"acc_x_mps2", Slot::kAcc, 0},   {"acc_y_mps2", Slot::kAcc, 1},
      {"acc_z_mps2", Slot::kAcc, 2},   {"mag_x_uT", Slot::kMag, 0},     {"mag_y_uT", Slot::kMag, 1},
      {"mag_z_uT", Slot::kMag, 2},     {"truth_w", Slot::kTruth, 0},    {"truth_x", Slot::kTruth, 1},
      {"truth_y", Slot::kTruth, 2},    {"truth_z", Slot::kTruth, 3},    {"scored", Slot::kScored, 0},
      {"magcal_x_uT", Slot::kMagCal, 0}, {"magcal_y_uT", Slot::kMagCal, 1}, {"magcal_z_uT", Slot::kMagCal, 2},
  };
  for (const auto& k : kKnown) {
    if (c.name == k.name) {
      c.slot = k.slot;
      c.axis = k.axis;
      return;
    }
  }
}

bool isSpace(char ch) { return ch == ' ' || ch == '\t'; }

// Splits [begin, end) at commas; fields are trimmed of spaces and tabs.
void splitFields(const char* begin, const char* end, std::vector<Field>& out) {
  out.clear();
  const char* p = begin;
  for (;;) {
    const char* fieldEnd = static_cast<const char*>(std::memchr(p, ',', static_cast<std::size_t>(end - p)));
    if (fieldEnd == nullptr) fieldEnd = end;
    const char* b = p;
    const char* e = fieldEnd;
    while (b < e && isSpace(*b)) ++b;
    while (e > b && isSpace(e[-1])) --e;
    out.push_back(Field{b, e, static_cast<std::size_t>(b - begin) + 1});
    if (fieldEnd == end) break;
    p = fieldEnd + 1;
  }
}

std::string quoted(const Field& f) {
  std::string s(f.begin, f.end);
  if (s.size() > 40) s = s.substr(0, 40) + "...";
  return "'" + s + "'";
}

// Parses a whole field as a double; false when it is not a number (empty, trailing characters).
bool parseNumber(const Field& f, double& value) {
  const char* b = f.begin;
  if (b < f.end && *b == '+') ++b;
  if (b == f.end) return false;
  const std::from_chars_result r = std::from_chars(b, f.end, value);
  if (r.ec == std::errc::result_out_of_range) {
    value = HUGE_VAL;  // "1e999": a number, but not a finite one
    return r.ptr == f.end;
  }
  return r.ec == std::errc() && r.ptr == f.end;
}

class Parser {
 public:
  explicit Parser(const std::string& fileName) : file_(fileName) {
    rec_.path = file_;
  }

  // One line without its '\n' (a trailing '\r' is dropped here); lineNo counts from 1.
  void line(const char* lineBegin, const char* lineEnd, std::size_t lineNo) {
    lastLine_ = lineNo;
    if (lineNo == 1 && lineEnd - lineBegin >= 3 && std::memcmp(lineBegin, "\xEF\xBB\xBF", 3) == 0) {
      lineBegin += 3;  // a UTF-8 byte-order mark (spreadsheet exports): not part of the text; columns count after it
    }
    const std::size_t length = static_cast<std::size_t>(lineEnd - lineBegin);
    const std::size_t checked = length < kMaxRecordingLineChars + 1 ? length : kMaxRecordingLineChars + 1;
    if (const void* nul = std::memchr(lineBegin, '\0', checked)) {
      fail(lineNo, static_cast<std::size_t>(static_cast<const char*>(nul) - lineBegin) + 1,
           "NUL byte in the text (a binary or damaged file, or UTF-16 text: save it as UTF-8)");
    }
    if (length > kMaxRecordingLineChars) {
      fail(lineNo, kMaxRecordingLineChars + 1,
           "line longer than " + std::to_string(kMaxRecordingLineChars) + " characters (not a recording?)");
    }
    if (lineEnd > lineBegin && lineEnd[-1] == '\r') --lineEnd;
    const char* q = lineBegin;
    while (q < lineEnd && isSpace(*q)) ++q;
    if (q == lineEnd) return;  // blank line
    if (*q == '#') {
      const char* c = q + 1;
      if (c < lineEnd && *c == ' ') ++c;
      rec_.comments.emplace_back(c, lineEnd);
      return;
    }
    splitFields(lineBegin, lineEnd, fields_);
    if (!haveHeader_) {
      readHeader(fields_, lineNo, rec_);
      haveHeader_ = true;
      headerLine_ = lineNo;
      return;
    }
    if (fields_.size() != columns_.size()) {
      const std::size_t col = fields_.size() < columns_.size() ? static_cast<std::size_t>(lineEnd - lineBegin) + 1
                                                               : fields_[columns_.size()].column;
      fail(lineNo, col,
           "expected " + std::to_string(columns_.size()) + " fields (as in the header), found " +
               std::to_string(fields_.size()));
    }
    RecordingSample s;
    bool truthUnknown = false;
    int magCalUnknown = 0;  // magcal fields that are nan: all three or none
    std::size_t magCalColumn = 1;
    std::size_t truthColumn = 1;
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      const Column& c = columns_[i];
      if (c.slot == Slot::kIgnored) continue;
      double v = 0.0;
      if (!parseNumber(fields_[i], v)) {
        fail(lineNo, fields_[i].column, "non-numeric value " + quoted(fields_[i]) + " in column " + c.name);
      }
      if (!std::isfinite(v)) {
        if (c.slot == Slot::kTruth && std::isnan(v)) {
          truthUnknown = true;
        } else if (c.slot == Slot::kMagCal && std::isnan(v)) {
          ++magCalUnknown;
          magCalColumn = fields_[i].column;
        } else {
          fail(lineNo, fields_[i].column,
               "non-finite value " + quoted(fields_[i]) + " in column " + c.name +
                   " (only the truth and magcal columns may be nan)");
        }
      } else if (std::fabs(v) > static_cast<double>(FLT_MAX)) {
        // The filters compute in float: this would become infinity there and nan after.
        fail(lineNo, fields_[i].column,
             "value " + quoted(fields_[i]) + " in column " + c.name +
                 " is beyond the float range (+-3.4e38) the filters compute in");
      }
      switch (c.slot) {
        case Slot::kTime:
          s.t = v;
          if (haveTime_ && v < lastT_) {
            std::ostringstream m;
            m.precision(9);
            m << "time goes backwards in column t_s: " << v << " after " << lastT_;
            fail(lineNo, fields_[i].column, m.str());
          }
          break;
        case Slot::kGyr: s.gyr[c.axis] = v; break;
        case Slot::kAcc: s.acc[c.axis] = v; break;
        case Slot::kMag: s.mag[c.axis] = v; break;
        case Slot::kMagCal: s.magCal[c.axis] = v; break;
        case Slot::kTruth:
          s.truth[c.axis] = v;
          if (c.axis == 0) truthColumn = fields_[i].column;
          break;
        case Slot::kScored:
          if (v != 0.0 && v != 1.0) {
            fail(lineNo, fields_[i].column, "column scored must be 0 or 1, found " + quoted(fields_[i]));
          }
          s.scored = v == 1.0;
          break;
        case Slot::kIgnored: break;
      }
    }
    if (magCalUnknown != 0 && magCalUnknown != 3) {
      fail(lineNo, magCalColumn, "partly nan calibrated field in columns magcal_x_uT..magcal_z_uT (nan in all "
                                 "three, for no calibration in use, or in none)");
    }
    if (rec_.hasTruth && !truthUnknown) {
      // A rotation is a unit quaternion; a zero one would be scored as a 90° error. The tolerance
      // admits rounded or slightly unnormalised truth (the metric normalises).
      const double n = std::sqrt(s.truth[0] * s.truth[0] + s.truth[1] * s.truth[1] + s.truth[2] * s.truth[2] +
                                 s.truth[3] * s.truth[3]);
      if (!(std::fabs(n - 1.0) <= kTruthLengthTolerance)) {
        std::ostringstream m;
        m.precision(6);
        m << "truth quaternion of length " << n << " in columns truth_w..truth_z (must be a unit quaternion "
          << "within " << kTruthLengthTolerance << ", or nan where unknown)";
        fail(lineNo, truthColumn, m.str());
      }
    }
    if (!rec_.hasTruth || truthUnknown) {
      for (double& v : s.truth) v = std::nan("");
    }
    haveTime_ = true;
    lastT_ = s.t;
    rec_.samples.push_back(s);
  }

  Recording finish() {
    if (!haveHeader_) fail(lastLine_, 0, "no header line (the file is empty or has only comments)");
    if (rec_.samples.empty()) fail(headerLine_, 1, "no samples after the header line");
    return std::move(rec_);
  }

 private:
  static constexpr double kTruthLengthTolerance = 0.1;

  [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& message) const {
    throw RecordingError(file_, line, column, message);
  }

  void readHeader(const std::vector<Field>& fields, std::size_t lineNo, Recording& rec) {
    columns_.clear();
    int seen[8][4] = {};
    for (const Field& f : fields) {
      Column c;
      c.name.assign(f.begin, f.end);
      if (c.name.empty()) fail(lineNo, f.column, "empty column name in the header");
      for (const Column& other : columns_) {
        if (other.name == c.name) fail(lineNo, f.column, "duplicate column " + c.name + " in the header");
      }
      classify(c);
      seen[static_cast<int>(c.slot)][c.axis] = 1;
      columns_.push_back(c);
    }
    const char* required[] = {"t_s", "gyr_x_dps", "gyr_y_dps", "gyr_z_dps", "acc_x_mps2", "acc_y_mps2", "acc_z_mps2"};
    for (const char* name : required) {
      bool found = false;
      for (const Column& c : columns_) found = found || c.name == name;
      if (!found) {
        fail(lineNo, 1, std::string("missing required column ") + name +
                            " (a header line must name t_s, gyr_x/y/z_dps and acc_x/y/z_mps2)");
      }
    }
    // How many of a group's columns the header names.
    const auto named = [&seen](Slot slot, int axes) {
      int n = 0;
      for (int a = 0; a < axes; ++a) n += seen[static_cast<int>(slot)][a];
      return n;
    };
    const int mag = named(Slot::kMag, 3);
    if (mag != 0 && mag != 3) fail(lineNo, 1, "incomplete magnetometer columns: need all of mag_x_uT, mag_y_uT, mag_z_uT");
    const int magCal = named(Slot::kMagCal, 3);
    if (magCal != 0 && magCal != 3)
      fail(lineNo, 1, "incomplete calibrated magnetometer columns: need all of magcal_x_uT, magcal_y_uT, magcal_z_uT");
    const int truth = named(Slot::kTruth, 4);
    if (truth != 0 && truth != 4) fail(lineNo, 1, "incomplete truth columns: need all of truth_w, truth_x, truth_y, truth_z");
    rec.hasMag = mag == 3;
    rec.hasMagCal = magCal == 3;
    rec.hasTruth = truth == 4;
    rec.hasScored = seen[static_cast<int>(Slot::kScored)][0] != 0;
  }

  std::string file_;
  Recording rec_;
  std::vector<Column> columns_;
  std::vector<Field> fields_;
  bool haveHeader_ = false;
  std::size_t headerLine_ = 0;
  std::size_t lastLine_ = 0;
  bool haveTime_ = false;
  double lastT_ = 0.0;
};

}  // namespace

Recording parseRecording(const std::string& text, const std::string& fileName) {
  Parser parser(fileName);
  const char* p = text.data();
  const char* const end = p + text.size();
  std::size_t lineNo = 0;
  while (p < end) {
    const char* lineEnd = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    const char* next = lineEnd ? lineEnd + 1 : end;
    if (lineEnd == nullptr) lineEnd = end;
    parser.line(p, lineEnd, ++lineNo);
    p = next;
  }
  return parser.finish();
}

Recording readRecording(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw RecordingError(path, 0, 0, std::string("cannot open the file: ") + std::strerror(errno));
  struct Closer {
    std::FILE* f;
    ~Closer() { std::fclose(f); }
  } closer{f};
  // Line by line through a fixed buffer: memory is the samples plus at most one line of
  // kMaxRecordingLineChars (a longer one is an error), whatever the file holds.
  Parser parser(path);
  std::string pending;  // the start of a line that continues in the next block
  std::size_t lineNo = 0;
  std::vector<char> buffer(1 << 16);
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), f)) > 0) {
    const char* p = buffer.data();
    const char* const end = p + n;
    while (p < end) {
      const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
      if (nl == nullptr) {
        pending.append(p, end);
        // Too long already: the parser reports it (or a NUL before the limit) without reading on.
        if (pending.size() > kMaxRecordingLineChars) parser.line(pending.data(), pending.data() + pending.size(), lineNo + 1);
        break;
      }
      if (pending.empty()) {
        parser.line(p, nl, ++lineNo);
      } else {
        pending.append(p, nl);
        parser.line(pending.data(), pending.data() + pending.size(), ++lineNo);
        pending.clear();
      }
      p = nl + 1;
    }
  }
  if (std::ferror(f) != 0) throw RecordingError(path, 0, 0, "cannot read the file (is it a folder?)");
  if (!pending.empty()) parser.line(pending.data(), pending.data() + pending.size(), ++lineNo);
  return parser.finish();
}

}  // namespace vrrec
