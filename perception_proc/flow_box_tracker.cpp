#include "flow_box_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace ildvs::perception {
namespace {

// Lucas-Kanade reports a point as found on any image, a flat one included; its error (the mean absolute grey
// difference between the point's 15 x 15 patch before and after) tells whether what it found looks like what
// it followed. A textured patch followed correctly stays within a few grey levels (noise, compression); one
// that vanished or was covered differs by tens.
constexpr float kMaxPatchError = 20.0f;

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

cv::Point2d centroid(const std::vector<cv::Point2f>& p) {
  cv::Point2d c(0, 0);
  for (const auto& q : p)
    c += cv::Point2d(q.x, q.y);
  return c * (1.0 / static_cast<double>(p.size()));
}

}  // namespace

void FlowBoxTracker::drop() {
  box_.reset();
  points_.clear();
  prev_.release();
}

bool FlowBoxTracker::anchor(const cv::Mat& gray, const Box& box) {
  drop();
  const cv::Rect image(0, 0, gray.cols, gray.rows);
  const cv::Rect r =
      cv::Rect(cv::Point(static_cast<int>(std::floor(box.u_min)), static_cast<int>(std::floor(box.v_min))),
               cv::Point(static_cast<int>(std::ceil(box.u_max)), static_cast<int>(std::ceil(box.v_max)))) &
      image;
  if (r.width < 4 || r.height < 4) return false;
  // The minimum distance scales with the box so a large box does not spend all its points on one corner.
  // Searched in the box's region only: the corner measure over the whole image costs milliseconds.
  const double min_distance = std::max(2.0, std::min(r.width, r.height) / 16.0);
  cv::goodFeaturesToTrack(gray(r), points_, params_.max_points, 0.01, min_distance);
  for (auto& p : points_)
    p += cv::Point2f(static_cast<float>(r.x), static_cast<float>(r.y));
  if (static_cast<int>(points_.size()) < params_.min_points) {
    points_.clear();
    return false;
  }
  prev_ = gray.clone();
  box_ = box;
  return true;
}

std::optional<Box> FlowBoxTracker::advance(const cv::Mat& gray) {
  if (!box_) return std::nullopt;
  std::vector<cv::Point2f> next;
  std::vector<unsigned char> status;
  std::vector<float> error;
  cv::calcOpticalFlowPyrLK(prev_, gray, points_, next, status, error, cv::Size(15, 15), 2);
  std::vector<cv::Point2f> from, to;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (status[i] && error[i] <= kMaxPatchError) {
      from.push_back(points_[i]);
      to.push_back(next[i]);
    }
  }
  if (static_cast<int>(from.size()) < params_.min_points) {
    drop();
    return std::nullopt;
  }
  std::vector<double> dx, dy;
  for (std::size_t i = 0; i < from.size(); ++i) {
    dx.push_back(to[i].x - from[i].x);
    dy.push_back(to[i].y - from[i].y);
  }
  const double mx = median(dx), my = median(dy);
  // Points that moved unlike the rest slid onto the background or an occluder: forget them.
  std::vector<cv::Point2f> kept_from, kept_to;
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (std::hypot(dx[i] - mx, dy[i] - my) <= 2.0 + 0.1 * std::hypot(mx, my)) {
      kept_from.push_back(from[i]);
      kept_to.push_back(to[i]);
    }
  }
  if (static_cast<int>(kept_from.size()) < params_.min_points) {
    drop();
    return std::nullopt;
  }
  const cv::Point2d c_from = centroid(kept_from), c_to = centroid(kept_to);
  std::vector<double> ratios;
  for (std::size_t i = 0; i < kept_from.size(); ++i) {
    const double d_from = cv::norm(cv::Point2d(kept_from[i].x, kept_from[i].y) - c_from);
    if (d_from > 1.0) ratios.push_back(cv::norm(cv::Point2d(kept_to[i].x, kept_to[i].y) - c_to) / d_from);
  }
  const double scale = ratios.empty() ? 1.0 : median(ratios);
  const double cu = 0.5 * (box_->u_min + box_->u_max) + mx, cv_ = 0.5 * (box_->v_min + box_->v_max) + my;
  const double hw = 0.5 * box_->width() * scale, hh = 0.5 * box_->height() * scale;
  box_ = Box{cu - hw, cv_ - hh, cu + hw, cv_ + hh};
  points_ = std::move(kept_to);
  prev_ = gray.clone();
  return box_;
}

}  // namespace ildvs::perception
