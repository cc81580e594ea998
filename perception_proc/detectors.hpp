// Factories of the individual backends (make_detector in detector.cpp picks one from the config).
#pragma once

#include <memory>

#include "detector.hpp"

namespace ildvs::perception {

std::unique_ptr<Detector> make_yolo_detector(const DetectorConfig& config);
std::unique_ptr<Detector> make_centernet_detector(const DetectorConfig& config);
std::unique_ptr<Detector> make_nanodet_detector(const DetectorConfig& config);
std::unique_ptr<Detector> make_color_detector(const DetectorConfig& config);

}  // namespace ildvs::perception
