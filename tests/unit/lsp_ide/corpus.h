#pragma once
// Every .rcl text of the repository (golden tests with and without errors, examples, codegen
// corpus): the properties of the editor features must hold on all of them.

#include <string>
#include <vector>

namespace rcl::lsp::testing {

struct CorpusFile {
  std::string name;
  std::string text;
};

const std::vector<CorpusFile>& corpus();

} // namespace rcl::lsp::testing
