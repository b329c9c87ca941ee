# `cmake --graphviz=FILE`: the libraries, plugins and programs with their links, without
# the layering probes of cmake/layering.cmake, which exist only for ctest's dvp_layering.
set(GRAPHVIZ_IGNORE_TARGETS "dvp_layering_probe_[0-9]+")
