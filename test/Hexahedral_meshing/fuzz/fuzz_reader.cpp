// libFuzzer target for one of the package's readers (chosen at compile time):
//   HM_FUZZ_EXT   the file extension the bytes are written with (".off", ".mesh", ...)
//   HM_FUZZ_KIND  0 = IO::read_surface, 1 = IO::read_tetrahedral_mesh, 2 = IO::read_hex_mesh
// Readers take file names, so each input is written to a private temporary file.  A reader
// may reject the input (Hexahedral_meshing::Error); anything else -- a crash, a sanitizer
// report, another exception, a CGAL assertion -- is a finding.
#include <CGAL/Hexahedral_meshing/IO/surface_io.h>
#include <CGAL/Hexahedral_meshing/IO/tet_io.h>
#include <CGAL/Hexahedral_meshing/IO/hex_io.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

namespace HM = CGAL::Hexahedral_meshing;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const std::string path = "/tmp/hm_fuzz_" + std::to_string(getpid()) + HM_FUZZ_EXT;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try
  {
#if HM_FUZZ_KIND == 0
    HM::IO::read_surface(path);
#elif HM_FUZZ_KIND == 1
    HM::IO::read_tetrahedral_mesh(path);
#else
    HM::IO::read_hex_mesh(path);
#endif
  }
  catch(const HM::Error&)
  {
    // a rejected input: the expected outcome for most fuzzed bytes
  }
  return 0;
}
