# The long-chain pictures: the space-time heat map (a layer the GUI's tab and the CLI's figure
# share) and the transmission along the chain. Built on ui/sweep's figure helpers.
if(NOT TARGET chainlab_sweepui)
  return()
endif()
set(CMAKE_AUTOMOC ON)
add_library(chainlab_spacetimeui STATIC
  SpaceTimeLayer.cpp SpaceTimeLayer.hpp
  LongChainFigures.cpp LongChainFigures.hpp
)
target_include_directories(chainlab_spacetimeui PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(chainlab_spacetimeui PUBLIC chainlab_sweepui)
target_compile_options(chainlab_spacetimeui PRIVATE ${CHAINLAB_WARNINGS})
set_target_properties(chainlab_spacetimeui PROPERTIES POSITION_INDEPENDENT_CODE ON)
chainlab_use_qt_pch(chainlab_spacetimeui)
chainlab_unity_build(chainlab_spacetimeui)
