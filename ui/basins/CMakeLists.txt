# Basins of attraction and multistability maps: the categorical map plot, its figures (also
# drawn offscreen by chainlab-cli's figure plugin) and the dock. Built on ui/sweep's pieces.
if(NOT TARGET chainlab_sweepui)
  return()
endif()
set(CMAKE_AUTOMOC ON)
add_library(chainlab_basinsui STATIC
  CategoricalMapPlot.cpp CategoricalMapPlot.hpp
  BasinGrids.cpp BasinGrids.hpp
  BasinFigures.cpp BasinFigures.hpp
  BasinDock.cpp BasinDock.hpp
  MultistabilityDock.cpp MultistabilityDock.hpp
  GridAxisFields.cpp GridAxisFields.hpp
)
target_include_directories(chainlab_basinsui PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(chainlab_basinsui PUBLIC chainlab_sweepui)
target_compile_options(chainlab_basinsui PRIVATE ${CHAINLAB_WARNINGS})
set_target_properties(chainlab_basinsui PROPERTIES POSITION_INDEPENDENT_CODE ON)
chainlab_use_qt_pch(chainlab_basinsui)
chainlab_unity_build(chainlab_basinsui)
