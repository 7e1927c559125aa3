# The compiler: source text, diagnostics, grammar data, lexer, parser (and later semantic
# analysis, CFG and code generation). Nothing here depends on verifier/ or lsp/.

# --- source text and diagnostics -------------------------------------------------------------
add_library(rcl_source STATIC source/source_text.cpp)
target_include_directories(rcl_source PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(diagnostics)

# --- grammar data: the command table and the LL(1) grammar tool ------------------------------
# The built-in command table is grammar/commands.yaml, embedded as a string.
set(RCL_COMMANDS_YAML ${PROJECT_SOURCE_DIR}/grammar/commands.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RCL_COMMANDS_YAML})
file(READ ${RCL_COMMANDS_YAML} RCL_COMMANDS_YAML_TEXT)
configure_file(grammar/builtin_commands.cpp.in ${RCL_GENERATED_DIR}/builtin_commands.cpp @ONLY)

# Small shared helpers with no dependencies: did-you-mean spelling, the one number formatter,
# percent-encoding.
add_library(rcl_support STATIC
  support/spelling.cpp
  support/number_format.cpp
  support/percent_encoding.cpp)
target_include_directories(rcl_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_library(rcl_grammar STATIC
  grammar/command_table.cpp
  ${RCL_GENERATED_DIR}/builtin_commands.cpp
  lexer/token.cpp)
target_include_directories(rcl_grammar PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcl_grammar PUBLIC rcl_source rcl_support PRIVATE yaml-cpp)

add_subdirectory(lexer)

# The LL(1) grammar machinery, and the tool that turns grammar/rcl.grammar into the parser's
# table at build time (a conflict stops the build with a message naming both productions). The
# tool, rcl-grammar, is tools/rcl-grammar/.
add_library(rcl_grammar_analysis STATIC grammar/grammar_reader.cpp grammar/ll1.cpp)
target_include_directories(rcl_grammar_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

set(RCL_GRAMMAR_FILE ${PROJECT_SOURCE_DIR}/grammar/rcl.grammar)
set(RCL_LL1_HEADER ${RCL_GENERATED_DIR}/parser/ll1_tables.h)
add_custom_command(
  OUTPUT ${RCL_LL1_HEADER}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RCL_GENERATED_DIR}/parser
  COMMAND rcl-grammar ${RCL_GRAMMAR_FILE} --emit-header ${RCL_LL1_HEADER}
  DEPENDS rcl-grammar ${RCL_GRAMMAR_FILE}
  COMMENT "Checking grammar/rcl.grammar is LL(1) and generating the parser table"
  VERBATIM)
add_custom_target(rcl_ll1_tables DEPENDS ${RCL_LL1_HEADER})

# --- parser ----------------------------------------------------------------------------------
add_library(rcl_parser STATIC
  parser/ast.cpp
  parser/parser.cpp
  parser/syntax_errors.cpp
  parser/foreign_constructs.cpp
  parser/fix_edits.cpp
  parser/tree_builder.cpp)
add_dependencies(rcl_parser rcl_ll1_tables)
target_include_directories(rcl_parser PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_BINARY_DIR})
target_link_libraries(rcl_parser PUBLIC rcl_lexer rcl_grammar rcl_diagnostics)

# --- the pipeline every tool starts from -----------------------------------------------------
# --- control-flow graph and semantic analysis ------------------------------------------------
add_library(rcl_cfg STATIC cfg/cfg_builder.cpp cfg/cfg_export.cpp)
target_include_directories(rcl_cfg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcl_cfg PUBLIC rcl_parser PRIVATE nlohmann_json::nlohmann_json)

# RCL's Python semantics on known values (values/python_ops.h): sema's constant folding and the
# verifier's evaluator both take every operator's result from it. It reads only the operator
# enum of parser/ast.h (header-only), so it needs rcl_source and not the parser.
add_library(rcl_values STATIC values/python_ops.cpp)
target_include_directories(rcl_values PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcl_values PUBLIC rcl_source)

add_library(rcl_sema STATIC
  sema/abstract_value.cpp
  sema/analyzer.cpp
  sema/commands.cpp
  sema/expressions.cpp
  sema/fixes.cpp
  sema/incremental.cpp
  sema/flow_state.cpp
  sema/nesting.cpp
  sema/operators.cpp
  sema/statements.cpp
  sema/types.cpp)
target_include_directories(rcl_sema PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcl_sema PUBLIC rcl_parser rcl_grammar rcl_diagnostics rcl_values)

add_library(rcl_compiler STATIC pipeline/compilation.cpp pipeline/feedback.cpp)
target_include_directories(rcl_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcl_compiler PUBLIC rcl_parser rcl_cfg rcl_sema rcl_diagnostics)

# --- the generation prompt (VeBot Fig. 4(a)), generated from the command table ---------------
add_library(rcl_prompt STATIC
  prompt/prompt.cpp
  prompt/command_section.cpp
  prompt/command_description.cpp
  prompt/environment_section.cpp
  prompt/examples.cpp
  prompt/lexical_section.cpp
  prompt/mistakes.cpp
  prompt/statement_section.cpp
  prompt/text.cpp)
target_include_directories(rcl_prompt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcl_prompt PUBLIC rcl_grammar rcl_parser)

# --- Python code generation (the module a verified program or segment runs as) -------------
add_library(rcl_codegen STATIC
  codegen/python_emitter.cpp
  codegen/python_validation.cpp
  codegen/python_expressions.cpp
  codegen/python_literals.cpp)
target_include_directories(rcl_codegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcl_codegen PUBLIC rcl_parser rcl_grammar rcl_source)

# --- the formatter (rclc format, the language server's formatting) ---------------------------
add_library(rcl_format STATIC format/formatter.cpp format/spacing.cpp)
target_include_directories(rcl_format PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcl_format PUBLIC rcl_compiler)
