# Sweep / Map dock and its plots. Also used offscreen by chainlab-cli for PNGs.
set(CMAKE_AUTOMOC ON)
add_library(chainlab_sweepui STATIC
  SweepFigures.cpp SweepFigures.hpp
  FigureExportDialog.cpp FigureExportDialog.hpp
  SweepPlot.cpp SweepPlot.hpp
  ClickablePlot.cpp ClickablePlot.hpp
  MapPlot.cpp MapPlot.hpp
  SweepDock.cpp SweepDock.hpp
  DockForm.cpp DockForm.hpp
  DockRun.cpp DockRun.hpp
)
target_include_directories(chainlab_sweepui PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(chainlab_sweepui PUBLIC chainlab::core Qt6::Widgets Qt6::PrintSupport
                                              Qt6::Svg QCustomPlotQt6::QCustomPlotQt6)
if(TARGET chainlab_palette)
  target_link_libraries(chainlab_sweepui PUBLIC chainlab_palette)
else()
  # Built before (or without) ui/: take the shared colours directly.
  target_sources(chainlab_sweepui PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../Palette.cpp)
  target_include_directories(chainlab_sweepui PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
endif()
if(TARGET chainlab_figure)  # the figure base (ui/plots/Figure)
  target_link_libraries(chainlab_sweepui PUBLIC chainlab_figure)
endif()
target_compile_options(chainlab_sweepui PRIVATE ${CHAINLAB_WARNINGS})
set_target_properties(chainlab_sweepui PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CHAINLAB_PCH)  # the GUI targets' precompiled header (see ui/CMakeLists.txt)
  target_precompile_headers(chainlab_sweepui PRIVATE <qcustomplot.h>)
endif()
chainlab_unity_build(chainlab_sweepui)
