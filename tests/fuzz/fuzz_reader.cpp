// libFuzzer harness of one point-cloud reader (chosen at compile time by FUZZ_READER):
// every input must end in a cloud whose points are finite floats or in IoError; anything
// else (another exception, a crash, a sanitizer report, a hang, a memory blow-up) is a find.
#include "featurelines/errors.h"
#include "io/readers/readers.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace {

featurelines::PointCloud read(featurelines::detail::Input& in, const std::uint8_t* data,
                              std::size_t size) {
  using namespace featurelines::detail;
#if FUZZ_READER == 1
  (void)data, (void)size;
  return read_ply(in);
#elif FUZZ_READER == 2
  (void)data, (void)size;
  return read_off(in);
#elif FUZZ_READER == 3
  (void)data, (void)size;
  return read_obj(in);
#elif FUZZ_READER == 4
  // The flavour from the input's length, so the corpus need not change to reach each.
  const TextFlavour flavour = size % 3 == 0 ? TextFlavour::kXyz
                              : size % 3 == 1 ? TextFlavour::kPts
                                              : TextFlavour::kCsv;
  (void)data;
  return read_text(in, flavour, "");
#elif FUZZ_READER == 5
  (void)data, (void)size;
  return read_las(in);
#else
#error "FUZZ_READER must be 1 (PLY), 2 (OFF), 3 (OBJ), 4 (text) or 5 (LAS)"
#endif
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  featurelines::detail::Input in("fuzz input", reinterpret_cast<const char*>(data), size);
  try {
    const featurelines::PointCloud cloud = read(in, data, size);
    if (!cloud.normals.empty() && cloud.normals.size() != cloud.points.size()) std::abort();
    for (const auto& p : cloud.points)
      for (int d = 0; d < 3; ++d)
        if (!std::isfinite(p[d])) std::abort();
    if (cloud.description.empty()) std::abort();
  } catch (const featurelines::IoError& e) {
    // The message must be one line.
    for (const char* c = e.what(); *c; ++c)
      if (*c == '\n') std::abort();
  }
  return 0;
}
