tva_add_test(test_control
  SOURCES test_reference_model.cpp test_upper_controller.cpp test_driver.cpp test_drive_demand.cpp
  LIBS tva_control
  LABELS control)
