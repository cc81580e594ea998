// Where frames come from: a V4L2 camera (through OpenCV's VideoCapture), a video file, a directory of
// images or the simulated camera (sim_source.hpp), behind one small interface so the loop and the tests do
// not care which.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "dds/entity.hpp"
#include "perception_config.hpp"

namespace ildvs::perception {

struct Frame {
  cv::Mat image;                     // BGR, 8 bits per channel
  std::int64_t stamp_ns = 0;         // CLOCK_REALTIME at capture (the DDS source timestamp)
  std::int64_t capture_mono_ns = 0;  // CLOCK_MONOTONIC at capture
  std::uint64_t index = 0;           // 0-based count of frames the source delivered or failed on
  std::string origin;                // file name or device, for logs and annotation
};

enum class ReadStatus {
  frame,  // `frame` holds a new image
  error,  // this frame could not be read (corrupt file, camera gone): `error` says why; the source goes on
  end,    // a finite source is exhausted
};

struct ReadResult {
  ReadStatus status = ReadStatus::end;
  std::string error;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Blocks until the next frame (or its failure). Never throws for per-frame problems.
  virtual ReadResult read(Frame& frame) = 0;
  virtual std::string describe() const = 0;
};

// Throws std::runtime_error when a file source cannot be opened at all (a missing directory, a file OpenCV
// cannot decode as video) or the sim source's DDS reader cannot be set up. A camera that is absent is not an
// error here: read() reports it and retries. `dds_settings` (empty: the DDS layer's default lookup) is the
// process's DDS settings file, which the sim source uses to read the robot's pose.
std::unique_ptr<FrameSource> make_frame_source(const SourceConfig& config,
                                               const std::string& dds_settings = {});

// The clocks of the samples (CLOCK_REALTIME for stamp_ns, CLOCK_MONOTONIC for capture_mono_ns), shared with
// the DDS layer so both sides of the wire read the same clocks.
using ildvs::clock::monotonic_ns;
using ildvs::clock::realtime_ns;

}  // namespace ildvs::perception
