// The HTML report of vrduino-eval: one self-contained page, inline SVG, no scripts.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Report.h"

namespace vreval {

namespace {

const char* const kColours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
const int kPlotWidth = 960;    // px, the data area
const int kPanelHeight = 120;  // px
const int kLeft = 60, kRight = 20, kGap = 34;
const std::size_t kBuckets = 640;  // min/max pairs per line: enough detail, small file

std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string num(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

// A "nice" step (1, 2 or 5 · 10^k) giving about `count` ticks over span.
double niceStep(double span, int count) {
  if (!(span > 0.0)) return 1.0;
  const double raw = span / count;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

double percentile(std::vector<double> v, double p) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

struct Panel {
  double t0, t1;  // s
  double y0, y1;  // value range
  int top;        // px
  double x(double t) const { return kLeft + (t - t0) / (t1 - t0) * kPlotWidth; }
  double y(double v) const {
    const double c = std::min(std::max(v, y0), y1);
    return top + kPanelHeight - (c - y0) / (y1 - y0) * kPanelHeight;
  }
};

// A polyline of (t, v), reduced to the min and max of each of kBuckets time slices, broken where
// samples are missing (a gap of more than 5 median steps).
void polyline(std::string& svg, const Panel& p, const std::vector<double>& t, const std::vector<double>& v,
              const char* colour, double width) {
  if (t.size() < 2) return;
  std::vector<double> steps;
  for (std::size_t i = 1; i < t.size() && i < 2000; ++i) steps.push_back(t[i] - t[i - 1]);
  const double gap = 5.0 * percentile(steps, 0.5) + 1e-9;
  const double slice = (p.t1 - p.t0) / static_cast<double>(kBuckets);
  std::string points;
  auto flush = [&]() {
    if (!points.empty()) {
      svg += "<polyline fill=\"none\" stroke=\"" + std::string(colour) + "\" stroke-width=\"" + num(width, 1) +
             "\" points=\"" + points + "\"/>\n";
    }
    points.clear();
  };
  auto add = [&](double tt, double vv) { points += num(p.x(tt), 1) + "," + num(p.y(vv), 1) + " "; };
  std::size_t i = 0;
  while (i < t.size()) {
    const long bucket = static_cast<long>((t[i] - p.t0) / slice);
    std::size_t lo = i, hi = i, j = i;
    for (; j < t.size() && static_cast<long>((t[j] - p.t0) / slice) == bucket; ++j) {
      if (j > i && t[j] - t[j - 1] > gap) break;
      if (v[j] < v[lo]) lo = j;
      if (v[j] > v[hi]) hi = j;
    }
    if (lo <= hi) {
      add(t[lo], v[lo]);
      if (hi != lo) add(t[hi], v[hi]);
    } else {
      add(t[hi], v[hi]);
      add(t[lo], v[lo]);
    }
    if (j < t.size() && j > 0 && t[j] - t[j - 1] > gap) flush();
    i = j;
  }
  flush();
}

void axes(std::string& svg, const Panel& p, const std::string& title, bool timeLabels, double clippedAt) {
  svg += "<rect x=\"" + num(kLeft, 0) + "\" y=\"" + num(p.top, 0) + "\" width=\"" + num(kPlotWidth, 0) +
         "\" height=\"" + num(kPanelHeight, 0) + "\" fill=\"none\" stroke=\"#999\"/>\n";
  svg += "<text x=\"" + num(kLeft, 0) + "\" y=\"" + num(p.top - 5, 0) + "\" class=\"t\">" + esc(title);
  if (std::isfinite(clippedAt)) svg += " (clipped at " + num(clippedAt, 1) + ")";
  svg += "</text>\n";
  const double ys = niceStep(p.y1 - p.y0, 4);
  for (double v = std::ceil(p.y0 / ys) * ys; v <= p.y1 + 1e-9; v += ys) {
    const double y = p.y(v);
    svg += "<line x1=\"" + num(kLeft, 0) + "\" x2=\"" + num(kLeft + kPlotWidth, 0) + "\" y1=\"" + num(y, 1) + "\" y2=\"" +
           num(y, 1) + "\" stroke=\"#eee\"/>";
    svg += "<text x=\"" + num(kLeft - 4, 0) + "\" y=\"" + num(y + 4, 1) + "\" text-anchor=\"end\">" +
           num(v, ys < 1.0 ? (ys < 0.1 ? 2 : 1) : 0) + "</text>\n";
  }
  const double ts = niceStep(p.t1 - p.t0, 10);
  for (double t = std::ceil(p.t0 / ts) * ts; t <= p.t1 + 1e-9; t += ts) {
    const double x = p.x(t);
    svg += "<line x1=\"" + num(x, 1) + "\" x2=\"" + num(x, 1) + "\" y1=\"" + num(p.top + kPanelHeight, 0) + "\" y2=\"" +
           num(p.top + kPanelHeight + 4, 0) + "\" stroke=\"#999\"/>";
    if (timeLabels) {
      svg += "<text x=\"" + num(x, 1) + "\" y=\"" + num(p.top + kPanelHeight + 16, 0) + "\" text-anchor=\"middle\">" +
             num(t, 0) + "</text>";
    }
    svg += "\n";
  }
  if (timeLabels) {
    svg += "<text x=\"" + num(kLeft + kPlotWidth, 0) + "\" y=\"" + num(p.top + kPanelHeight + 30, 0) +
           "\" text-anchor=\"end\">time (s)</text>\n";
  }
}

// Grey bands where the samples are not scored (the rest phase at the start, ...).
void unscoredBands(std::string& svg, const Panel& p, const Motion& m) {
  std::size_t i = 0;
  while (i < m.t.size()) {
    if (m.scored[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < m.t.size() && !m.scored[j]) ++j;
    const double x0 = p.x(m.t[i]), x1 = p.x(m.t[j - 1]);
    svg += "<rect x=\"" + num(x0, 1) + "\" y=\"" + num(p.top, 0) + "\" width=\"" + num(std::max(x1 - x0, 0.5), 1) +
           "\" height=\"" + num(kPanelHeight, 0) + "\" fill=\"#f3f3f3\"/>\n";
    i = j;
  }
}

// The y range of an error panel: up to the largest 99th percentile, but at most 5 times the median
// filter's, so that one failing filter does not flatten the others (it is drawn clipped).
void errorRange(const std::vector<const std::vector<double>*>& series, bool symmetric, double& y0, double& y1,
                double& clippedAt) {
  std::vector<double> p99;
  double largest = 0.0;
  for (const std::vector<double>* s : series) {
    std::vector<double> a;
    for (double v : *s) a.push_back(std::fabs(v));
    p99.push_back(percentile(a, 0.99));
    for (double v : a) largest = std::max(largest, v);
  }
  double top = 1.0;
  if (!p99.empty()) {
    std::vector<double> sorted = p99;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[sorted.size() / 2];
    top = std::min(sorted.back(), 5.0 * std::max(median, 0.1)) * 1.1;
  }
  top = std::max(top, 0.1);
  clippedAt = largest > top ? top : std::nan("");
  y1 = top;
  y0 = symmetric ? -top : 0.0;
}

}  // namespace

void writeHtmlReport(std::ostream& out, const Evaluation& ev) {
  std::string html;
  html +=
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>vrduino-eval report</title>\n"
      "<style>body{font:14px sans-serif;margin:20px;color:#222}table{border-collapse:collapse;margin:8px 0}"
      "td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}th:first-child,td:first-child{text-align:left}"
      "svg text{font:11px sans-serif;fill:#333}svg text.t{font-weight:bold}.key span{display:inline-block;"
      "margin-right:16px}.key i{display:inline-block;width:18px;height:3px;vertical-align:middle;margin-right:4px}"
      "</style></head><body>\n<h1>Filter evaluation</h1>\n"
      "<p>BROAD metric with the 6D heading alignment (docs/evaluation.md): RMS per trial in degrees over the scored "
      "samples with truth; heading drift is the least-squares slope of the aligned heading error. Means over trials; "
      "drift as the mean of the absolute per-trial drift. Grey: samples not scored.</p>\n";
  html += "<table><tr><th>filter</th><th>inclination °</th><th>total °</th><th>heading °</th><th>drift °/min</th></tr>\n";
  for (std::size_t f = 0; f < ev.runs.size(); ++f) {
    const vrmetric::Summary& m = ev.summaries[f];
    html += "<tr><td><span style=\"color:" + std::string(kColours[f % 8]) + "\">&#9632;</span> " + esc(ev.runs[f].label) +
            "</td><td>" + num(m.inclinationDeg, 2) + "</td><td>" + num(m.totalDeg, 2) + "</td><td>" + num(m.headingDeg, 2) +
            "</td><td>" + num(m.headingDriftDegPerMin, 2) + "</td></tr>\n";
  }
  html += "</table>\n<p class=\"key\">";
  for (std::size_t f = 0; f < ev.runs.size(); ++f) {
    html += "<span><i style=\"background:" + std::string(kColours[f % 8]) + "\"></i>" + esc(ev.runs[f].label) + "</span>";
  }
  html += "</p>\n";
  for (const TrialEvaluation& trial : ev.trials) {
    html += "<h2>" + esc(trial.name) + "</h2>\n<table><tr><th>filter</th><th>inclination °</th><th>total °</th>"
            "<th>heading °</th><th>drift °/min</th></tr>\n";
    for (std::size_t f = 0; f < ev.runs.size(); ++f) {
      const vrmetric::TrialScore& s = trial.results[f].score;
      html += "<tr><td>" + esc(ev.runs[f].label) + "</td><td>" + num(s.inclinationDeg, 2) + "</td><td>" + num(s.totalDeg, 2) +
              "</td><td>" + num(s.headingDeg, 2) + "</td><td>" + num(s.headingDriftDegPerMin, 2) + "</td></tr>\n";
    }
    html += "</table>\n";
    if (trial.motion.t.size() < 2) continue;
    const int panels = 4;
    const int height = kGap + panels * (kPanelHeight + kGap) + 10;
    std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kLeft + kPlotWidth + kRight, 0) +
                      "\" height=\"" + num(height, 0) + "\">\n";
    Panel p{trial.motion.t.front(), trial.motion.t.back(), 0.0, 1.0, kGap};
    if (!(p.t1 > p.t0)) p.t1 = p.t0 + 1.0;
    // 1. Inclination error.
    std::vector<const std::vector<double>*> incl, head;
    for (const vrmetric::TrialResult& r : trial.results) {
      incl.push_back(&r.series.inclinationDeg);
      head.push_back(&r.series.headingUnwrappedDeg);
    }
    double clipped;
    errorRange(incl, false, p.y0, p.y1, clipped);
    unscoredBands(svg, p, trial.motion);
    axes(svg, p, "inclination error (°)", false, clipped);
    for (std::size_t f = 0; f < trial.results.size(); ++f) {
      polyline(svg, p, trial.results[f].series.t, trial.results[f].series.inclinationDeg, kColours[f % 8], 1.2);
    }
    // 2. Heading error, aligned and unwrapped (signed): its slope is the drift.
    p.top += kPanelHeight + kGap;
    errorRange(head, true, p.y0, p.y1, clipped);
    unscoredBands(svg, p, trial.motion);
    axes(svg, p, "heading error after the alignment (°, signed: its slope is the drift)", false, clipped);
    for (std::size_t f = 0; f < trial.results.size(); ++f) {
      polyline(svg, p, trial.results[f].series.t, trial.results[f].series.headingUnwrappedDeg, kColours[f % 8], 1.2);
    }
    // 3. |angular rate|.
    p.top += kPanelHeight + kGap;
    p.y0 = 0.0;
    p.y1 = std::max(1.0, *std::max_element(trial.motion.rateDps.begin(), trial.motion.rateDps.end()) * 1.05);
    unscoredBands(svg, p, trial.motion);
    axes(svg, p, "motion: |angular rate| (°/s)", false, std::nan(""));
    polyline(svg, p, trial.motion.t, trial.motion.rateDps, "#444", 1.0);
    // 4. |acc| − g.
    p.top += kPanelHeight + kGap;
    double lo = 0.0, hi = 0.0;
    for (double v : trial.motion.accExcessMps2) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    p.y0 = std::min(lo * 1.05, -0.5);
    p.y1 = std::max(hi * 1.05, 0.5);
    unscoredBands(svg, p, trial.motion);
    axes(svg, p, "motion: |acc| − 9.81 (m/s²): linear acceleration, taps, vibration", true, std::nan(""));
    polyline(svg, p, trial.motion.t, trial.motion.accExcessMps2, "#444", 1.0);
    svg += "</svg>\n";
    html += svg;
  }
  html += "</body></html>\n";
  out << html;
}

}  // namespace vreval
