# The diagnostic model and its renderers (render.h): terminal, JSON, SARIF and LLM feedback.
add_library(rcl_diagnostics STATIC
  codes.cpp
  diagnostic.cpp
  render_text.cpp
  render_human.cpp
  render_json.cpp
  read_json.cpp
  render_sarif.cpp
  render_llm.cpp)
target_include_directories(rcl_diagnostics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# PUBLIC because render_json.h hands out nlohmann objects; render.h itself does not include it.
target_link_libraries(rcl_diagnostics PUBLIC rcl_source nlohmann_json::nlohmann_json PRIVATE rcl_support)
