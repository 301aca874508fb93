# tests/rtl/link (labels rtl, link): the frame decoder and encoder RTL against their cycle models
# in hls/link, every output after every edge (README.md). The Verilated models come from
# rtl/link/CMakeLists.txt; the random streams from tests/hls_link/link_stream.hpp.
# tva_add_test passes one label through gtest_discover_tests (a second one would be read as a
# property name): "rtl" there, "link" for every test of this folder as a directory label.
set_property(DIRECTORY APPEND PROPERTY LABELS link)
# The bench top tva_frame_rx_pair.sv: the decoder at both payload sizes on one byte stream.
tva_rtl_unit(tva_rtl_link_rx_pair TOP tva_frame_rx_pair
  SOURCES ${TVA_RTL_DIR}/link/tva_frame_rx.sv ${CMAKE_CURRENT_SOURCE_DIR}/tva_frame_rx_pair.sv
  LABELS link)
foreach(_t rx rx_pair tx)
  tva_add_test(test_rtl_link_${_t} SOURCES test_frame_${_t}.cpp
    LIBS tva_rtl_link_${_t} tva_hls_link LABELS rtl)
  target_include_directories(test_rtl_link_${_t} PRIVATE ${CMAKE_SOURCE_DIR}/tb/rtl
    ${CMAKE_SOURCE_DIR}/tests/hls_link)
endforeach()
