# Enum ↔ name tables (header only): one lookup instead of a switch per enum.
ildvs_library(ildvs_names)
