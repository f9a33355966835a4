# actsee::tables: estimation of p(t'|t,theta,occl) from calibration clusters,
# the Ceres MAP fit, and the writer of the binary table (tables/FORMAT.md).
# It links actsee::planner (std + core) for the one table type,
# planner::ObservationTable.
# Ceres and OpenCV stay PRIVATE here (docs/design.md section 2).
actsee_add_library(tables SOURCES
  calibration_input.cc
  concentration.cc
  confusable.cc
  estimate_table.cc
  fit_driver.cc
  look_pairs.cc
  soft_counts.cc
  synthetic_table.cc
  table_compare.cc
  table_file.cc
  table_fit.cc
  table_picture.cc
  PUBLIC actsee::core actsee::planner actsee::datagen actsee::models
  PRIVATE Ceres::ceres fmt::fmt opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(actsee_tables SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

if(ACTSEE_INSTALL)
  actsee_install_component(tables TARGETS actsee_tables HEADER_DIRS tables REQUIRES core planner datagen models
    DEPENDENCIES Ceres fmt "OpenCV COMPONENTS core imgproc imgcodecs")
endif()
