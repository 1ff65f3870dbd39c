# bt/: the behavior-tree runtime, pabt::bt. Standard library only (docs/architecture.md).
add_library(pabt_bt
  action.cpp
  control_node.cpp
  decorator.cpp
  dot_export.cpp
  max_tries.cpp
  node.cpp
  parallel.cpp
  ppa_fallback.cpp
  repeat.cpp
  string_arena.cpp
  timeout.cpp
  tree.cpp
  xml_export.cpp
  xml_import.cpp
  xml_reader.cpp
)
target_include_directories(pabt_bt PUBLIC $<BUILD_INTERFACE:${PABT_SOURCE_ROOT}>)
target_link_libraries(pabt_bt PRIVATE $<BUILD_INTERFACE:pabt_options>)
target_compile_features(pabt_bt PUBLIC cxx_std_20)
pabt_export_library(pabt_bt NAME bt COMPONENT bt)
pabt_install_headers(bt EXCLUDE examples)

add_executable(pabt_ball_example examples/ball_example.cpp)
target_link_libraries(pabt_ball_example PRIVATE pabt_bt pabt_options)
