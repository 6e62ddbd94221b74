# The Lyapunov exponents dock: its worker, its convergence plot and its form.
set(CMAKE_AUTOMOC ON)
add_library(chainlab_lyapunovui STATIC
  LyapunovRun.cpp LyapunovRun.hpp
  LyapunovPlot.cpp LyapunovPlot.hpp
  LyapunovPanel.cpp LyapunovPanel.hpp
)
target_include_directories(chainlab_lyapunovui PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
# ui/sweep's DockRun, Export menu and figure size dialog.
target_link_libraries(chainlab_lyapunovui PUBLIC chainlab_sweepui chainlab::core chainlab_palette
                                                 Qt6::Widgets Qt6::PrintSupport
                                                 QCustomPlotQt6::QCustomPlotQt6)
target_compile_options(chainlab_lyapunovui PRIVATE ${CHAINLAB_WARNINGS})
set_target_properties(chainlab_lyapunovui PROPERTIES POSITION_INDEPENDENT_CODE ON)
chainlab_use_qt_pch(chainlab_lyapunovui)
chainlab_unity_build(chainlab_lyapunovui)
