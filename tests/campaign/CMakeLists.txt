# tests/campaign: scripts/campaign/tva_campaign.py on small campaigns of tva_sim runs. Label
# campaign: expansion, the local pool, resuming, failures, merge. Label slurm: a one-node Slurm
# cluster brought up on this machine (scripts/campaign/slurm_local.sh, under the build folder) and
# the same campaign through the Slurm and the local backends, result files compared byte for byte.
if(NOT TARGET tva_sim)
  message(STATUS "tests/campaign: no tva_sim in this configuration; the campaign tests are left out")
  return()
endif()
if(NOT TVA_PYTHON3)
  message(STATUS "tests/campaign: /usr/bin/python3 not found; the campaign tests are left out")
  return()
endif()
foreach(_mode local slurm)
  set(_label ${_mode})
  if(_mode STREQUAL "local")
    set(_label campaign)
  endif()
  set(_extra)
  if(_mode STREQUAL "local")
    # main_job.toml's programs: the board's fault bench (RTL) and the sweep (tools)
    set(_extra "$<$<AND:$<TARGET_EXISTS:tva_link_faults>,$<TARGET_EXISTS:tva_wordlength_sweep>>:--main-job>")
  endif()
  add_test(NAME campaign_${_mode}
    COMMAND ${TVA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign.py
            --build ${CMAKE_BINARY_DIR} --mode ${_mode} ${_extra})
  set_tests_properties(campaign_${_mode} PROPERTIES LABELS ${_label} TIMEOUT 300)
endforeach()
set_tests_properties(campaign_slurm PROPERTIES RESOURCE_LOCK slurm_cluster DEPENDS campaign_local
                     SKIP_RETURN_CODE 77)
