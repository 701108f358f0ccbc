# core: the chain model, the error model's vocabulary, units, file errors, the
# YAML position reader and atomic file output.
kinegen_component(core
  SOURCES src/chain_model.cpp src/error_model.cpp src/file_error.cpp src/atomic_file.cpp src/chain_views.cpp src/run_program.cpp src/interrupt_cleanup.cpp src/value_checks.cpp src/tree_model.cpp
  DEPENDS codegen
  PUBLIC yaml-cpp
  FIND yaml-cpp)
