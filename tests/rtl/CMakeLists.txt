# rtl tests (label "rtl"): each RTL part against its C++ model, bit for bit and cycle by cycle.
# One folder per rtl/ part; the verilated libraries come from rtl/<part>/CMakeLists.txt.
foreach(_part rng arith setup swarm top uart link board)
  add_subdirectory(${_part})
endforeach()
# The hierarchy of rtl/: every module reached from the FPGA top (structure/README.md).
add_subdirectory(structure)
