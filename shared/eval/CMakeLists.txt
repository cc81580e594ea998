# The paper's evaluation as pure code: the drop model, the per-run metrics and statistics, the protocol
# (object layouts, trial starts, seeds). The run modes live in tools/ildvs/evaluate.
ildvs_library(ildvs_eval SOURCES drop_model.cpp metrics.cpp protocol.cpp DEPS ildvs_core ildvs_text)
