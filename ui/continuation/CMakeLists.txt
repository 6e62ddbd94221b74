# Frequency-response dock: continued branches of steady states, their events and spectra. Built
# on ui/sweep's pieces (the click-to-cell helper, the typeset labels, the form fields).
if(NOT TARGET chainlab_sweepui)
  return()
endif()
set(CMAKE_AUTOMOC ON)
add_library(chainlab_continuationui STATIC
  ResponseDiagram.cpp ResponseDiagram.hpp
  FrequencyResponsePlot.cpp FrequencyResponsePlot.hpp
  MultiplierPlot.cpp MultiplierPlot.hpp
  ContinuationDock.cpp ContinuationDock.hpp
)
target_include_directories(chainlab_continuationui PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(chainlab_continuationui PUBLIC chainlab_sweepui)
target_compile_options(chainlab_continuationui PRIVATE ${CHAINLAB_WARNINGS})
set_target_properties(chainlab_continuationui PROPERTIES POSITION_INDEPENDENT_CODE ON)
chainlab_use_qt_pch(chainlab_continuationui)
chainlab_unity_build(chainlab_continuationui)
