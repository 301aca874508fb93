# rtl/uart: the link UART, 8N1, clocks per bit set at run time (README.md). TVA_RTL_UART_SOURCES
# lists the sources (after the package) for the board top that instantiates them.
set(TVA_RTL_UART_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_uart_rx.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_uart_tx.sv
    CACHE INTERNAL "rtl/uart sources")
tva_rtl_unit(tva_rtl_uart_rx TOP tva_uart_rx
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tva_uart_rx.sv LABELS uart)
tva_rtl_unit(tva_rtl_uart_tx TOP tva_uart_tx
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tva_uart_tx.sv LABELS uart)

# Formal: Yosys proves the `ifdef FORMAL` assertions of each module by temporal induction from
# reset (no SymbiYosys needed: /work/shared/TOOLCHAIN.md). Exit status 1 on a counterexample.
if(TVA_YOSYS_EXE)
  foreach(_m tva_uart_rx tva_uart_tx)
    add_test(NAME rtl_formal_${_m}
      COMMAND ${TVA_YOSYS_EXE} -q -p "read_verilog -sv -formal -I${TVA_RTL_GEN_DIR} ${TVA_RTL_PKG} ${CMAKE_CURRENT_SOURCE_DIR}/${_m}.sv; prep -top ${_m}; async2sync; dffunmap; sat -tempinduct -prove-asserts -set-init-zero -set-at 1 rst_ni 0 -seq 1 -maxsteps 8 -verify")
    set_tests_properties(rtl_formal_${_m} PROPERTIES LABELS "rtl;uart")
  endforeach()
endif()
