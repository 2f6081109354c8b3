// Writes or checks the shipped MeshLab scripts, made from the library's parameter table.
//
//   featurelines_mlx basic|all|paper              print the script of a filter
//   featurelines_mlx basic|all|paper --check FILE exit 1 (with the difference) unless FILE is it
// (paper: the basic filter with "The paper's method" on.)
//
// Regenerate samples/*.mlx after a parameter changes:
//   build/plugin/featurelines_mlx basic > samples/feature_lines.mlx
//   build/plugin/featurelines_mlx all > samples/feature_lines_all_parameters.mlx
//   build/plugin/featurelines_mlx paper > samples/feature_lines_paper.mlx
#include "../filter_definition.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

int main(int argc, char** argv) {
  using featurelines::meshlab::FilterVariant;
  const std::string which = argc > 1 ? argv[1] : "";
  if ((which != "basic" && which != "all" && which != "paper") || (argc != 2 && argc != 4) ||
      (argc == 4 && std::string(argv[2]) != "--check")) {
    std::fprintf(stderr, "usage: featurelines_mlx basic|all|paper [--check FILE]\n");
    return 2;
  }
  const std::string script = featurelines::meshlab::filter_script(
      which == "all" ? FilterVariant::all_parameters : FilterVariant::basic, which == "paper");
  if (argc == 2) {
    std::fputs(script.c_str(), stdout);
    return 0;
  }
  std::ifstream file(argv[3], std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  if (file && text.str() == script) return 0;
  std::fprintf(stderr,
               "%s is not the script the parameter table gives; regenerate it with\n"
               "  featurelines_mlx %s > %s\nExpected:\n%s",
               argv[3], which.c_str(), argv[3], script.c_str());
  return 1;
}
