# rcl_verifier_api: the verifier's API (verify.h): one pass, the closed loop, the LLM feedback,
# the one verification JSON and the prompt's world description. Every tool reaches the verifier
# through it (docs/ARCHITECTURE.md, "The verifier API"). Only verification_json.cpp includes the
# JSON library's implementation parts it needs; nothing here prints.
add_library(rcl_verifier_api STATIC
  verify.cpp
  closed_loop.cpp
  feedback.cpp
  clearance.cpp
  verification_json.cpp
  environment.cpp)
target_include_directories(rcl_verifier_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rcl_verifier_api
  PUBLIC rcl_runtime rcl_simulator rcl_prompt rcl_diagnostics nlohmann_json::nlohmann_json)
