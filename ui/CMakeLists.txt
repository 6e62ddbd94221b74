# The Qt front end. Palette is its own small library so that the chain view (ui/chainview,
# linked by chainlab_ui) can share the colours without linking back to chainlab_ui.
set(CMAKE_AUTOMOC ON)

# One precompiled header of Qt Widgets/PrintSupport and QCustomPlot for every target that
# includes them: qcustomplot.h pulls in whole Qt modules, 5 s of each of ~50 translation units'
# 6-12 s. chainlab_sweepui (ui/sweep) builds it: it has the fewest Qt definitions (Core, Gui,
# Widgets, PrintSupport), and GCC takes a header precompiled with fewer macros but refuses one
# with a macro the user lacks (CMake's -Winvalid-pch reports that). The same warning flags
# matter too: -Wpedantic changes a predefined macro (__cpp_runtime_arrays). Off in the clang
# tsan preset, whose compiler checks a precompiled header's macros by other rules.
option(CHAINLAB_PCH "Precompile the Qt and QCustomPlot headers of the GUI targets" ON)
function(chainlab_use_qt_pch target)
  if(CHAINLAB_PCH)
    target_precompile_headers(${target} REUSE_FROM chainlab_sweepui)
    # chainlab_sweepui writes SVG figures: its header is precompiled with QT_SVG_LIB.
    target_link_libraries(${target} PRIVATE Qt6::Svg)
    # An executable's sources include their own moc output, so its mocs_compilation.cpp is
    # empty: loading the precompiled header would be all of its compile time.
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      get_target_property(dir ${target} BINARY_DIR)
      set_source_files_properties(${dir}/${target}_autogen/mocs_compilation.cpp
                                  TARGET_DIRECTORY ${target} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    endif()
  endif()
endfunction()

add_library(chainlab_palette STATIC Palette.cpp Palette.hpp)
target_include_directories(chainlab_palette PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(chainlab_palette PUBLIC Qt6::Gui)
target_compile_options(chainlab_palette PRIVATE ${CHAINLAB_WARNINGS})
set_target_properties(chainlab_palette PROPERTIES POSITION_INDEPENDENT_CODE ON)

# PNG encoding and atomic PNG files (files/PngFile), for the figures, the chain view and the
# screenshots alike.
add_library(chainlab_pngfile STATIC files/PngFile.cpp files/PngFile.hpp)
target_include_directories(chainlab_pngfile PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(chainlab_pngfile PUBLIC chainlab::core Qt6::Gui)
target_compile_options(chainlab_pngfile PRIVATE ${CHAINLAB_WARNINGS})
set_target_properties(chainlab_pngfile PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The figure base of every plot (plots/Figure: presentation mode, atomic export), a small library
# of its own so that ui/sweep's and the docks' figures, built before chainlab_ui, derive from it.
add_library(chainlab_figure STATIC plots/Figure.cpp plots/Figure.hpp plots/FigureFile.cpp
                                   plots/FigureFile.hpp)
target_include_directories(chainlab_figure PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(chainlab_figure PUBLIC chainlab::core chainlab_pngfile Qt6::Widgets Qt6::PrintSupport Qt6::Svg
                                             QCustomPlotQt6::QCustomPlotQt6)
target_compile_options(chainlab_figure PRIVATE ${CHAINLAB_WARNINGS})
set_target_properties(chainlab_figure PROPERTIES POSITION_INDEPENDENT_CODE ON)

foreach(sub chainview sweep bifurcation lyapunov basins continuation spacetime)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()

add_library(chainlab_ui STATIC
  # The live session: the simulation's controller and worker, the trace and its analysis.
  live/TraceStore.cpp live/TraceStore.hpp
  live/SimulationWorker.cpp live/SimulationWorker.hpp
  live/SimulationController.cpp live/SimulationController.hpp
  live/LiveAnalysis.cpp live/LiveAnalysis.hpp live/QuietLanes.cpp live/QuietLanes.hpp
  live/StopReason.cpp live/StopReason.hpp
  live/FrameScheduler.cpp live/FrameScheduler.hpp
  live/LiveSession.cpp live/LiveSession.hpp
  # The plots: one file per view.
  plots/DotThinning.cpp plots/DotThinning.hpp
  plots/ColumnDecimation.cpp plots/ColumnDecimation.hpp
  plots/PlotBase.cpp plots/PlotBase.hpp plots/PlotContext.hpp
  plots/LiveGraph.cpp plots/LiveGraph.hpp
  plots/TimeSeriesPlot.cpp plots/TimeSeriesPlot.hpp
  plots/PhasePlot.cpp plots/PhasePlot.hpp
  plots/CorrelationPlot.cpp plots/CorrelationPlot.hpp
  plots/SectionPlot.cpp plots/SectionPlot.hpp plots/OscillatorBox.hpp
  plots/SpectrumPlot.cpp plots/SpectrumPlot.hpp
  plots/SpaceTimePlot.cpp plots/SpaceTimePlot.hpp
  plots/SlowFlowPlot.cpp plots/SlowFlowPlot.hpp
  plots/SlowFlowCurves.cpp plots/SlowFlowCurves.hpp
  plots/ModesPlot.cpp plots/ModesPlot.hpp
  plots/FrictionLawPlot.cpp plots/FrictionLawPlot.hpp
  # Sessions, autosave and export.
  files/SessionIO.cpp files/SessionIO.hpp
  files/Autosave.cpp files/Autosave.hpp
  files/Exporter.cpp files/Exporter.hpp
  files/FrameSequence.cpp files/FrameSequence.hpp
  files/FrameSequenceDialog.cpp files/FrameSequenceDialog.hpp
  # The window and its small widgets.
  BackgroundPriority.hpp
  ResponseStatus.cpp ResponseStatus.hpp
  SteadyText.cpp SteadyText.hpp
  NumberField.cpp NumberField.hpp
  ChainTables.cpp ChainTables.hpp
  ParameterPanel.cpp ParameterPanel.hpp
  ParameterHistory.cpp ParameterHistory.hpp
  OscillatorChooser.cpp OscillatorChooser.hpp
  MainWindow.cpp MainWindow.hpp
  MainWindowFiles.cpp
  MainWindowPresentation.cpp
  ScreenshotRun.cpp ScreenshotRun.hpp
  HelpBrowser.cpp HelpBrowser.hpp
  WindowSize.cpp WindowSize.hpp
  About.cpp About.hpp
)
# The window icon, built in (the installed one is in share/icons, not found from a build tree).
qt_add_resources(chainlab_ui chainlab_icons PREFIX /icons BASE ${PROJECT_SOURCE_DIR}/resources/icons
                 FILES ${PROJECT_SOURCE_DIR}/resources/icons/chainlab.svg)
add_library(chainlab::ui ALIAS chainlab_ui)
# The manual and the teaching guide, compiled in for the help window (:/docs/manual.md, …).
qt_add_resources(chainlab_ui chainlab_docs PREFIX /docs BASE ${PROJECT_SOURCE_DIR}/docs
  FILES ${PROJECT_SOURCE_DIR}/docs/manual.md ${PROJECT_SOURCE_DIR}/docs/teaching.md
        ${PROJECT_SOURCE_DIR}/docs/mpi-scaling.md)
target_include_directories(chainlab_ui PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(chainlab_ui PUBLIC chainlab::core chainlab_palette chainlab_figure Qt6::Widgets
                                         Qt6::PrintSupport Qt6::Svg QCustomPlotQt6::QCustomPlotQt6)
foreach(lib chainlab_chainview chainlab_sweepui chainlab_bifurcationui chainlab_lyapunovui
            chainlab_basinsui chainlab_continuationui chainlab_spacetimeui)
  if(TARGET ${lib})
    target_link_libraries(chainlab_ui PUBLIC ${lib})
  endif()
endforeach()
if(TARGET chainlab_sweepui)
  target_compile_definitions(chainlab_ui PRIVATE CHAINLAB_HAVE_SWEEPUI=1)
endif()
if(TARGET chainlab_bifurcationui)
  target_compile_definitions(chainlab_ui PRIVATE CHAINLAB_HAVE_BIFURCATIONUI=1)
endif()
if(TARGET chainlab_continuationui)
  target_compile_definitions(chainlab_ui PRIVATE CHAINLAB_HAVE_CONTINUATIONUI=1)
endif()
if(TARGET chainlab_basinsui)
  target_compile_definitions(chainlab_ui PRIVATE CHAINLAB_HAVE_BASINSUI=1)
endif()
target_compile_definitions(chainlab_ui PUBLIC CHAINLAB_VERSION_STRING="${PROJECT_VERSION}")
target_compile_options(chainlab_ui PRIVATE ${CHAINLAB_WARNINGS})
chainlab_use_qt_pch(chainlab_ui)
chainlab_unity_build(chainlab_ui)
