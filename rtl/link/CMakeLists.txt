# rtl/link: the framing layer of the serial link (README.md). TVA_RTL_LINK_SOURCES lists the
# board's sources (after the package) for the board top: the decoder and the encoder.
set(TVA_RTL_LINK_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_frame_rx.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_frame_tx.sv
    CACHE INTERNAL "rtl/link sources")
# Each module at its default parameter (lint and Yosys ctests come with tva_rtl_unit); the bench
# top with the decoder at both payload sizes is in tests/rtl/link.
tva_rtl_unit(tva_rtl_link_rx TOP tva_frame_rx
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tva_frame_rx.sv LABELS link)
tva_rtl_unit(tva_rtl_link_tx TOP tva_frame_tx
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tva_frame_tx.sv LABELS link)
