# bt/: the behavior-tree runtime. Standard library only (ARCHITECTURE.md).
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
target_include_directories(pabt_bt PUBLIC ${PABT_SOURCE_ROOT})
target_link_libraries(pabt_bt PRIVATE pabt_options)
target_compile_features(pabt_bt PUBLIC cxx_std_20)

add_executable(pabt_ball_example examples/ball_example.cpp)
target_link_libraries(pabt_ball_example PRIVATE pabt_bt pabt_options)
