// SPDX-License-Identifier: GPL-3.0-or-later
// Grows a hairstyle document with the installed HairFlow core and prints its strand count.
// Usage: hf_consumer DOC.json
#include <hf/io/document_io.h>
#include <hf/pipeline.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: hf_consumer DOC.json\n";
    return 2;
  }
  const std::filesystem::path path = argv[1];
  const auto document = hf::readDocument(path);
  if (!document) {
    std::cerr << "hf_consumer: " << document.error().message << '\n';
    return 1;
  }
  hf::Pipeline pipeline;
  const auto result = pipeline.run(*document, path.parent_path());
  if (!result) {
    std::cerr << "hf_consumer: " << result.error().message << '\n';
    return 1;
  }
  std::cout << result->allStrands().strandCount() << '\n';
  return 0;
}
