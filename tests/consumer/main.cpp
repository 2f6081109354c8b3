// A library user's program: samples the surface of a unit cube, extracts its feature lines,
// walks the face loops and writes the lines, through the installed headers only.
#include <featurelines/errors.h>
#include <featurelines/io.h>
#include <featurelines/pipeline.h>
#include <featurelines/version.h>
#include <featurelines/write_lines.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer OUTPUT.ply\n");
    return 2;
  }
  // The version macro comes from the installed, generated header.
  if (std::strcmp(FEATURELINES_VERSION_STRING, "0.1.0") < 0) return 1;
  // A 30 x 30 grid on each face of the unit cube.
  std::vector<featurelines::Vec3> points;
  const int n = 30;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          featurelines::Vec3 p;
          p[axis] = float(side);
          p[(axis + 1) % 3] = (i + 0.5f) / n;
          p[(axis + 2) % 3] = (j + 0.5f) / n;
          points.push_back(p);
        }
  try {
    const featurelines::Result result = featurelines::extract_feature_lines(points, {});
    const auto loops = featurelines::face_loops(result.lines);
    featurelines::write_lines(argv[1], result.lines);
    std::printf("featurelines %s: %zu line vertices, %zu edges, %zu face loops\n",
                FEATURELINES_VERSION_STRING, result.lines.n_vertices(), result.lines.n_edges(),
                loops.size());
    // The geometry is the library's tests' business; here: it links, runs and finds lines.
    return result.lines.n_edges() > 0 && !loops.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
