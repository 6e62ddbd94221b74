# The chain view: ChainScene (geometry, no GL), ChainRenderer (GL 3.3 core through one
# loader), its hosts (windowless EGL or OSMesa into a QImage; QOpenGLWidget) and the ChainView
# widget.
add_library(chainlab_chainview STATIC
  ChainFrame.hpp
  ChainScene.hpp ChainScene.cpp
  FlowLayout.hpp FlowLayout.cpp
  ChainOverlay.hpp ChainOverlay.cpp
  GlLoader.hpp GlFunctions.hpp GlFunctions.cpp
  ChainRenderer.hpp ChainRenderer.cpp
  OffscreenGlHost.hpp OffscreenGlHost.cpp
  ChainRenderThread.hpp ChainRenderThread.cpp
  EglHost.hpp EglHost.cpp
  ChainGLWidget.hpp ChainGLWidget.cpp
  ChainView.hpp ChainView.cpp
)
add_library(chainlab::chainview ALIAS chainlab_chainview)
set_target_properties(chainlab_chainview PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(chainlab_chainview PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
# EGL (and OSMesa) are linked, libGL is not: every GL entry point comes from a loader
# (GlFunctions.hpp).
target_link_libraries(chainlab_chainview
  PUBLIC chainlab::core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
  PRIVATE PkgConfig::EGL)
if(TARGET PkgConfig::OSMesa)
  target_sources(chainlab_chainview PRIVATE OSMesaHost.hpp OSMesaHost.cpp)
  target_link_libraries(chainlab_chainview PRIVATE PkgConfig::OSMesa)
  target_compile_definitions(chainlab_chainview PUBLIC CHAINLAB_HAVE_OSMESA)
  message(STATUS "Chain view: EGL and OSMesa hosts")
else()
  message(STATUS "Chain view: EGL host only (no libOSMesa)")
endif()
if(TARGET chainlab_pngfile)
  target_link_libraries(chainlab_chainview PRIVATE chainlab_pngfile)
else()
  target_sources(chainlab_chainview PRIVATE ../files/PngFile.cpp ../files/PngFile.hpp)
endif()
if(TARGET chainlab_palette)
  target_link_libraries(chainlab_chainview PUBLIC chainlab_palette)
else()
  target_sources(chainlab_chainview PRIVATE ../Palette.cpp ../Palette.hpp)
endif()
target_compile_options(chainlab_chainview PRIVATE ${CHAINLAB_WARNINGS})
