# Strict YAML configuration reading (yaml-cpp): typed, ranged, line-numbered errors, unknown keys rejected.
ildvs_library(ildvs_config SOURCES yaml_config.cpp DEPS yaml-cpp)
