add_executable(chainlab main.cpp)
target_link_libraries(chainlab PRIVATE chainlab::ui)
target_compile_options(chainlab PRIVATE ${CHAINLAB_WARNINGS})
chainlab_use_qt_pch(chainlab)
