#include "detector.hpp"

#include <stdexcept>

#include "detectors.hpp"

namespace ildvs::perception {

std::unique_ptr<Detector> make_detector(const DetectorConfig& c) {
  switch (c.kind) {
    case DetectorConfig::Kind::yolo:
      return make_yolo_detector(c);
    case DetectorConfig::Kind::centernet:
      return make_centernet_detector(c);
    case DetectorConfig::Kind::nanodet:
      return make_nanodet_detector(c);
    case DetectorConfig::Kind::color:
      return make_color_detector(c);
  }
  throw std::logic_error("unknown detector kind");
}

}  // namespace ildvs::perception
