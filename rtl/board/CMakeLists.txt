# rtl/board: the board top level (README.md): UART, frame codec and allocator. FST tracing is
# compiled in (opened on request: tva_sim --fst, TVA_FST).
set(TVA_RTL_BOARD_SOURCES
    ${TVA_RTL_TOP_SOURCES} ${TVA_RTL_UART_SOURCES} ${TVA_RTL_LINK_SOURCES}
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_board_top.sv
    CACHE INTERNAL "rtl/board sources")
tva_rtl_unit(tva_rtl_board TOP tva_board_top SOURCES ${TVA_RTL_BOARD_SOURCES} LABELS board TRACE)
