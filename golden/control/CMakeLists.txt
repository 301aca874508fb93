# Plant-side controllers: reference model (eqs. (1)-(4)), upper controller (Mz_ref, delta_f),
# preview driver, speed controller and the driver's drive demand (pedal).
add_library(tva_control STATIC
  reference_model.cpp
  upper_controller.cpp
  driver.cpp
  drive_demand.cpp)
target_include_directories(tva_control PUBLIC ${PROJECT_SOURCE_DIR}/golden)
target_link_libraries(tva_control PUBLIC tva_plant PRIVATE tva_warnings)
