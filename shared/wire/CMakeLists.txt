# The one mapping between the wire types (shared/dds, from the IDL) and the value types of the core and the
# controller: the features sample both ways and its JSON, the status codes (state, scheme, sigma split, fault
# bits) both ways, checked. Pure: no DDS calls.
find_package(nlohmann_json 3 REQUIRED)
ildvs_library(ildvs_wire SOURCES features_wire.cpp status_codes.cpp DEPS ildvs_dds ildvs_core ildvs_control nlohmann_json::nlohmann_json)
