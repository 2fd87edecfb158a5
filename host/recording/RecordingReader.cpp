// The strict CSV reader of Recording.h: the whole file is read at once and parsed in place.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cerrno>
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
enum class Slot { kIgnored, kTime, kGyr, kAcc, kMag, kTruth, kScored };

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
  Parser(const std::string& text, const std::string& fileName) : text_(text), file_(fileName) {}

  Recording run() {
    Recording rec;
    rec.path = file_;
    const char* p = text_.data();
    const char* const end = p + text_.size();
    std::size_t lineNo = 0;
    bool haveHeader = false;
    std::size_t headerLine = 0;
    bool haveTime = false;
    double lastT = 0.0;
    std::vector<Field> fields;
    while (p < end) {
      const char* lineEnd = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
      const char* next = lineEnd ? lineEnd + 1 : end;
      if (lineEnd == nullptr) lineEnd = end;
      if (lineEnd > p && lineEnd[-1] == '\r') --lineEnd;
      ++lineNo;
      const char* lineBegin = p;
      p = next;
      const char* q = lineBegin;
      while (q < lineEnd && isSpace(*q)) ++q;
      if (q == lineEnd) continue;  // blank line
      if (*q == '#') {
        const char* c = q + 1;
        if (c < lineEnd && *c == ' ') ++c;
        rec.comments.emplace_back(c, lineEnd);
        continue;
      }
      splitFields(lineBegin, lineEnd, fields);
      if (!haveHeader) {
        readHeader(fields, lineNo, rec);
        haveHeader = true;
        headerLine = lineNo;
        continue;
      }
      if (fields.size() != columns_.size()) {
        const std::size_t col = fields.size() < columns_.size()
                                    ? static_cast<std::size_t>(lineEnd - lineBegin) + 1
                                    : fields[columns_.size()].column;
        fail(lineNo, col,
             "expected " + std::to_string(columns_.size()) + " fields (as in the header), found " +
                 std::to_string(fields.size()));
      }
      RecordingSample s;
      bool truthUnknown = false;
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const Column& c = columns_[i];
        if (c.slot == Slot::kIgnored) continue;
        double v = 0.0;
        if (!parseNumber(fields[i], v)) {
          fail(lineNo, fields[i].column, "non-numeric value " + quoted(fields[i]) + " in column " + c.name);
        }
        if (!std::isfinite(v)) {
          if (c.slot == Slot::kTruth && std::isnan(v)) {
            truthUnknown = true;
          } else {
            fail(lineNo, fields[i].column,
                 "non-finite value " + quoted(fields[i]) + " in column " + c.name +
                     " (only the truth columns may be nan)");
          }
        }
        switch (c.slot) {
          case Slot::kTime:
            s.t = v;
            if (haveTime && v < lastT) {
              std::ostringstream m;
              m.precision(9);
              m << "time goes backwards in column t_s: " << v << " after " << lastT;
              fail(lineNo, fields[i].column, m.str());
            }
            break;
          case Slot::kGyr: s.gyr[c.axis] = v; break;
          case Slot::kAcc: s.acc[c.axis] = v; break;
          case Slot::kMag: s.mag[c.axis] = v; break;
          case Slot::kTruth: s.truth[c.axis] = v; break;
          case Slot::kScored:
            if (v != 0.0 && v != 1.0) {
              fail(lineNo, fields[i].column, "column scored must be 0 or 1, found " + quoted(fields[i]));
            }
            s.scored = v == 1.0;
            break;
          case Slot::kIgnored: break;
        }
      }
      if (!rec.hasTruth || truthUnknown) {
        for (double& v : s.truth) v = std::nan("");
      }
      haveTime = true;
      lastT = s.t;
      rec.samples.push_back(s);
    }
    if (!haveHeader) fail(lineNo, 0, "no header line (the file is empty or has only comments)");
    if (rec.samples.empty()) fail(headerLine, 1, "no samples after the header line");
    return rec;
  }

 private:
  [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& message) const {
    throw RecordingError(file_, line, column, message);
  }

  void readHeader(const std::vector<Field>& fields, std::size_t lineNo, Recording& rec) {
    columns_.clear();
    int seen[7][4] = {};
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
    const int mag = seen[static_cast<int>(Slot::kMag)][0] + seen[static_cast<int>(Slot::kMag)][1] +
                    seen[static_cast<int>(Slot::kMag)][2];
    if (mag != 0 && mag != 3) fail(lineNo, 1, "incomplete magnetometer columns: need all of mag_x_uT, mag_y_uT, mag_z_uT");
    int truth = 0;
    for (int a = 0; a < 4; ++a) truth += seen[static_cast<int>(Slot::kTruth)][a];
    if (truth != 0 && truth != 4) fail(lineNo, 1, "incomplete truth columns: need all of truth_w, truth_x, truth_y, truth_z");
    rec.hasMag = mag == 3;
    rec.hasTruth = truth == 4;
    rec.hasScored = seen[static_cast<int>(Slot::kScored)][0] != 0;
  }

  const std::string& text_;
  std::string file_;
  std::vector<Column> columns_;
};

}  // namespace

Recording parseRecording(const std::string& text, const std::string& fileName) {
  return Parser(text, fileName).run();
}

Recording readRecording(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw RecordingError(path, 0, 0, std::string("cannot open the file: ") + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) text.append(buffer, n);
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw RecordingError(path, 0, 0, "cannot read the file (is it a folder?)");
  return parseRecording(text, path);
}

}  // namespace vrrec
