#pragma once
// The sections of the generation prompt, each a block of text ending in a blank line.
// prompt.cpp puts them in order; each file renders one.

#include "grammar/command_table.h"
#include "prompt/environment.h"
#include "prompt/examples.h"

#include <string>

namespace rcl::prompt {

/// A fenced example block: ```rcl, the program, ```.
std::string exampleBlock(const std::string& program);

std::string roleSection();
std::string lexicalSection(const CommandTable& table);
std::string commandSection(const ExampleCommands& with);
std::string valuesSection(const ExampleCommands& with, const StatementExamples& examples);
std::string statementSection(const ExampleCommands& with, const StatementExamples& examples);
std::string mistakesSection(const ExampleCommands& with);
std::string environmentSection(const EnvironmentDescription& environment,
                               const ExampleCommands& with);
std::string taskSection(const std::string& task);

} // namespace rcl::prompt
