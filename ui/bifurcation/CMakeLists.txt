# Bifurcation dock and its diagram. Built on ui/sweep's pieces (the click-to-cell helper, the
# typeset axis labels, the form fields), so only with it.
if(NOT TARGET chainlab_sweepui)
  return()
endif()
set(CMAKE_AUTOMOC ON)
add_library(chainlab_bifurcationui STATIC
  BifurcationPlot.cpp BifurcationPlot.hpp
  BifurcationDock.cpp BifurcationDock.hpp BifurcationDockFiles.cpp
  DynamicsFigures.cpp DynamicsFigures.hpp
)
target_include_directories(chainlab_bifurcationui PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(chainlab_bifurcationui PUBLIC chainlab_sweepui)
target_compile_options(chainlab_bifurcationui PRIVATE ${CHAINLAB_WARNINGS})
set_target_properties(chainlab_bifurcationui PROPERTIES POSITION_INDEPENDENT_CODE ON)
chainlab_use_qt_pch(chainlab_bifurcationui)
chainlab_unity_build(chainlab_bifurcationui)
