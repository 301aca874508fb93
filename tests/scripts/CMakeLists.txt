# tests/scripts (label scripts): the report plots, scripts/plot_report.py and
# scripts/plot_compare.py, on the fixture tests/scripts/fixtures/report.json (traces written by
# check_plots.py), and on broken inputs that must fail with a clear message. Debian's Python only
# (/usr/bin/python3, where python3-matplotlib is installed); without matplotlib the entries are
# reported as skipped (exit status 77).
if(NOT TVA_PYTHON3)
  message(STATUS "tests/scripts: /usr/bin/python3 not found; the plot-script tests are left out")
  return()
endif()

set(_check ${CMAKE_CURRENT_SOURCE_DIR}/check_plots.py)
set(_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
foreach(_case
    "scripts_plot_report|report|plot_report.py"
    "scripts_plot_report_malformed|report-malformed|plot_report.py"
    "scripts_plot_compare|compare|plot_compare.py"
    "scripts_plot_compare_degraded|compare-degraded|plot_compare.py"
    "scripts_plot_compare_malformed|compare-malformed|plot_compare.py")
  string(REPLACE "|" ";" _f "${_case}")
  list(GET _f 0 _name)
  list(GET _f 1 _mode)
  list(GET _f 2 _script)
  add_test(NAME ${_name}
    COMMAND ${TVA_PYTHON3} ${_check} --mode ${_mode}
            --script ${CMAKE_SOURCE_DIR}/scripts/${_script} --fixtures ${_fixtures})
  set_tests_properties(${_name} PROPERTIES LABELS scripts SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()
