#include "plot/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "fileio/atomic_file.hpp"

namespace ildvs::plot {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(225, 225, 225);

cv::Scalar bgr(Color c) {
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
  void pad() {
    if (empty()) {
      lo = 0;
      hi = 1;
    } else if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
      const double d = std::max(std::abs(hi) * 0.05, 1e-9);
      lo -= d;
      hi += d;
    } else {
      const double d = 0.04 * (hi - lo);
      lo -= d;
      hi += d;
    }
  }
};

// Tick positions at 1, 2 or 5 × 10^k spacing, about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6) {
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) {
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

std::string tick_label(double v, bool log_y) {
  char buf[32];
  if (log_y) {
    std::snprintf(buf, sizeof buf, "1e%d", static_cast<int>(std::lround(v)));
  } else {
    std::snprintf(buf, sizeof buf, "%.4g", v);
  }
  return buf;
}

void put_text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& color,
              int align = 0 /* -1 left, 0 centre, 1 right */) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, 1, &base);
  int x = at.x;
  if (align == 0) x -= sz.width / 2;
  if (align == 1) x -= sz.width;
  cv::putText(img, s, {x, at.y + sz.height / 2}, kFont, scale, color, 1, cv::LINE_AA);
}

// A dashed segment a→b. `phase` (pixels into the current dash period) carries over from one segment to the
// next, so a polyline of many short segments is dashed along its length instead of drawing every short piece
// whole.
void draw_dashed(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& c, int thickness,
                 double& phase) {
  const double len = cv::norm(b - a);
  constexpr double dash = 8.0;
  double s = 0.0;
  while (s < len) {
    const double in_period = std::fmod(phase, 2 * dash);
    const bool on = in_period < dash;
    const double e = std::min(len, s + (on ? dash - in_period : 2 * dash - in_period));
    if (on) cv::line(img, a + (b - a) * (s / len), a + (b - a) * (e / len), c, thickness, cv::LINE_AA);
    phase += e - s;
    s = e;
  }
}

void draw_panel(cv::Mat& img, const Panel& p, std::size_t& colour_index) {
  const int w = img.cols;
  const int h = img.rows;
  const int left = 72;
  const int right = 16;
  const int top = p.title.empty() ? 16 : 34;
  const int bottom = 52;
  auto ty = [&](double y) { return p.log_y ? (y > 0 ? std::log10(y) : NAN) : y; };

  Range rx;
  Range ry;
  for (const auto& s : p.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(ty(s.y[i]))) {
        rx.add(s.x[i]);
        ry.add(ty(s.y[i]));
        if (s.bar_width > 0.0) {
          rx.add(s.x[i] - s.bar_width);
          rx.add(s.x[i] + s.bar_width);
          if (!p.log_y) ry.add(0.0);
        }
        if (i < s.y_error.size() && std::isfinite(s.y_error[i])) {
          ry.add(ty(s.y[i] + s.y_error[i]));
          ry.add(ty(s.y[i] - s.y_error[i]));
        }
      }
    }
  }
  for (double y : p.y_lines)
    ry.add(ty(y));
  rx.pad();
  ry.pad();

  double plot_w = w - left - right;
  double plot_h = h - top - bottom;
  if (p.equal_aspect) {
    // Grow the range of the axis with fewer units per pixel so both scales match.
    const double sx = (rx.hi - rx.lo) / plot_w;
    const double sy = (ry.hi - ry.lo) / plot_h;
    if (sx > sy) {
      const double c = 0.5 * (ry.lo + ry.hi);
      ry.lo = c - 0.5 * sx * plot_h;
      ry.hi = c + 0.5 * sx * plot_h;
    } else {
      const double c = 0.5 * (rx.lo + rx.hi);
      rx.lo = c - 0.5 * sy * plot_w;
      rx.hi = c + 0.5 * sy * plot_w;
    }
  }
  auto px = [&](double x, double y) {
    return cv::Point2d(left + (x - rx.lo) / (rx.hi - rx.lo) * plot_w,
                       top + (ry.hi - y) / (ry.hi - ry.lo) * plot_h);
  };

  std::vector<double> yticks;
  if (p.log_y) {
    for (double t = std::ceil(ry.lo); t <= ry.hi; t += 1.0)
      yticks.push_back(t);
    if (yticks.size() < 2) yticks = nice_ticks(ry.lo, ry.hi);
  } else {
    yticks = nice_ticks(ry.lo, ry.hi);
  }
  if (p.x_ticks.empty()) {
    for (double t : nice_ticks(rx.lo, rx.hi)) {
      const cv::Point2d a = px(t, ry.lo);
      cv::line(img, a, px(t, ry.hi), kGrid, 1);
      put_text(img, tick_label(t, false), {static_cast<int>(a.x), h - bottom + 14}, 0.4, kInk);
    }
  } else {
    for (const auto& [t, label] : p.x_ticks)
      put_text(img, label, {static_cast<int>(px(t, ry.lo).x), h - bottom + 14}, 0.4, kInk);
  }
  for (double t : yticks) {
    const cv::Point2d a = px(rx.lo, t);
    cv::line(img, a, px(rx.hi, t), kGrid, 1);
    put_text(img, tick_label(t, p.log_y && std::abs(t - std::round(t)) < 1e-9),
             {left - 6, static_cast<int>(a.y)}, 0.4, kInk, 1);
  }
  cv::rectangle(img, cv::Point(left, top), cv::Point(w - right, h - bottom), kInk, 1);
  for (double y : p.y_lines) {
    double phase = 0.0;
    draw_dashed(img, px(rx.lo, ty(y)), px(rx.hi, ty(y)), cv::Scalar(120, 120, 120), 1, phase);
  }

  std::vector<std::pair<std::string, cv::Scalar>> legend;
  for (const auto& s : p.series) {
    const cv::Scalar c = bgr(s.color ? *s.color : palette(colour_index++));
    if (!s.label.empty()) legend.emplace_back(s.label, c);
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.bar_width > 0.0) {
      for (std::size_t i = 0; i < n; ++i) {
        const double yv = ty(s.y[i]);
        if (!std::isfinite(s.x[i]) || !std::isfinite(yv)) continue;
        const double base = p.log_y ? ry.lo : 0.0;
        cv::rectangle(img, px(s.x[i] - s.bar_width / 2, base), px(s.x[i] + s.bar_width / 2, yv), c,
                      cv::FILLED);
      }
    }
    for (std::size_t i = 0; i < std::min(n, s.y_error.size()); ++i) {
      const double e = s.y_error[i];
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(e) || e <= 0.0) continue;
      const cv::Point2d lo = px(s.x[i], ty(s.y[i] - e)), hi = px(s.x[i], ty(s.y[i] + e));
      cv::line(img, lo, hi, kInk, 1, cv::LINE_AA);
      cv::line(img, lo - cv::Point2d(5, 0), lo + cv::Point2d(5, 0), kInk, 1, cv::LINE_AA);
      cv::line(img, hi - cv::Point2d(5, 0), hi + cv::Point2d(5, 0), kInk, 1, cv::LINE_AA);
    }
    if (s.bar_width > 0.0) continue;
    bool have_prev = false;
    cv::Point2d prev;
    double phase = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double yv = ty(s.y[i]);
      if (!std::isfinite(s.x[i]) || !std::isfinite(yv)) {
        have_prev = false;
        continue;
      }
      const cv::Point2d q = px(s.x[i], yv);
      if (n == 1) cv::circle(img, q, 3, c, cv::FILLED, cv::LINE_AA);
      if (have_prev) {
        if (s.dashed) {
          draw_dashed(img, prev, q, c, s.thickness, phase);
        } else {
          cv::line(img, prev, q, c, s.thickness, cv::LINE_AA);
        }
      }
      prev = q;
      have_prev = true;
    }
  }
  if (!p.title.empty()) put_text(img, p.title, {w / 2, 16}, 0.55, kInk);
  if (!p.x_label.empty()) put_text(img, p.x_label, {left + static_cast<int>(plot_w / 2), h - 18}, 0.45, kInk);
  if (!p.y_label.empty()) {
    // Vertical label: draw on a strip and rotate it.
    int base = 0;
    const cv::Size sz = cv::getTextSize(p.y_label, kFont, 0.45, 1, &base);
    cv::Mat strip(sz.height + 8, sz.width + 8, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(strip, p.y_label, {4, sz.height + 2}, kFont, 0.45, kInk, 1, cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int y0 = std::clamp(top + static_cast<int>(plot_h / 2) - rotated.rows / 2, 0, h - rotated.rows);
    if (rotated.rows <= h && rotated.cols <= left)
      rotated.copyTo(img(cv::Rect(2, y0, rotated.cols, rotated.rows)));
  }
  int ly = top + 12;
  for (const auto& [label, c] : legend) {
    int base = 0;
    const cv::Size sz = cv::getTextSize(label, kFont, 0.4, 1, &base);
    const int x1 = w - right - 10 - sz.width;
    cv::rectangle(img, cv::Point(x1 - 30, ly - 9), cv::Point(w - right - 4, ly + 9),
                  cv::Scalar(255, 255, 255), cv::FILLED);
    cv::line(img, cv::Point(x1 - 26, ly), cv::Point(x1 - 6, ly), c, 2, cv::LINE_AA);
    put_text(img, label, {x1, ly}, 0.4, kInk, -1);
    ly += 18;
  }
}

}  // namespace

Color palette(std::size_t i) {
  static constexpr Color kColors[] = {{31, 119, 180},  {255, 127, 14}, {44, 160, 44},   {214, 39, 40},
                                      {148, 103, 189}, {140, 86, 75},  {227, 119, 194}, {127, 127, 127},
                                      {188, 189, 34},  {23, 190, 207}};
  return kColors[i % std::size(kColors)];
}

void save_png(const Figure& f, const std::string& path) {
  const int cols = std::max(1, f.columns);
  const int rows = std::max<int>(1, (static_cast<int>(f.panels.size()) + cols - 1) / cols);
  const int title_h = f.title.empty() ? 0 : 32;
  cv::Mat img(title_h + rows * f.panel_height, cols * f.panel_width, CV_8UC3, cv::Scalar(255, 255, 255));
  if (!f.title.empty()) put_text(img, f.title, {img.cols / 2, 16}, 0.65, kInk);
  for (std::size_t i = 0; i < f.panels.size(); ++i) {
    const int r = static_cast<int>(i) / cols;
    const int c = static_cast<int>(i) % cols;
    cv::Mat roi =
        img(cv::Rect(c * f.panel_width, title_h + r * f.panel_height, f.panel_width, f.panel_height));
    std::size_t panel_colours = 0;
    draw_panel(roi, f.panels[i], panel_colours);
  }
  // Encoded in memory and written whole (fileio): an interrupted or failed write leaves the previous picture,
  // never a torn PNG that a viewer or a report would show as the run's.
  std::vector<std::uint8_t> png;
  bool ok = false;
  try {
    ok = cv::imencode(".png", img, png);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot encode plot '" + path + "': " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot encode plot '" + path + "'");
  fileio::write_file_atomically(path,
                                std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace ildvs::plot
