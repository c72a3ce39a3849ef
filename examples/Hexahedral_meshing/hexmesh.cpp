// hexmesh: the command line of the Hexahedral_meshing package.
//
//   hexmesh [INPUT] [-o|--output PREFIX] [--tet-size R] [--hex-size R] [--feature-angle DEG]
//           [--refine-surface DEG]
//           [--repair] [--frames FILE] [--diffusion-steps N] [--stop-after STAGE]
//           [--threads N] [--resmoothing M] [--max-memory MIB] [--quiet] [-h|--help]
//
// Exit codes: 0 success, 2 bad input or options (message on stderr, no file written),
// 3 no valid hex mesh (the report is still written, with the reason).

#include "hexmesh_input.h"

#include <CGAL/Hexahedral_meshing/pipeline.h>
#include <CGAL/Hexahedral_meshing/IO/tet_io.h>
#include <CGAL/Hexahedral_meshing/IO/hex_io.h>
#include <CGAL/Hexahedral_meshing/IO/singularity_graph_io.h>
#include <CGAL/Hexahedral_meshing/IO/integer_grid_map_io.h>
#include <CGAL/Hexahedral_meshing/internal/io_utils.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <new>
#include <string>
#include <sys/stat.h>

namespace HM = CGAL::Hexahedral_meshing;

namespace {

const char* usage =
  "Usage: hexmesh [INPUT] [options]\n"
  "Meshes the volume bounded by a closed surface (or a tet mesh) with hexahedra.\n"
  "\n"
  "INPUT              surface (.off .obj .stl .ply), tet mesh (.mesh .vtk), or\n"
  "                   shape:cube, shape:box-with-hole, shape:cylinder, shape:torus,\n"
  "                   shape:ridge, shape:bent-tube;\n"
  "                   default: data/fandisk.off\n"
  "  -o, --output P   output prefix (default: the input's name in the current directory);\n"
  "                   writes P.tets.mesh, P.singularities.vtk, P.hex.mesh, P.hex.vtk,\n"
  "                   P.report.json (and P.map.vtk, the parametrized tets, after\n"
  "                   --stop-after map or when the map fails)\n"
  "  --tet-size R     largest tet edge length relative to the bounding-box diagonal\n"
  "                   (default 0.03; smaller at thin parts: ~8 tets across a tube)\n"
  "  --hex-size R     hex edge length relative to the bounding-box diagonal (default 0.05)\n"
  "  --feature-angle D  sharp-edge threshold in degrees, in (0, 180) (default 30)\n"
  "  --refine-surface D  before meshing, refine the surface (Loop subdivision, feature\n"
  "                   curves kept as creases) until neighbouring triangles off the curves\n"
  "                   turn by at most D degrees, at most 3 steps (default 0: as given)\n"
  "  --repair         repair a self-intersecting, open or non-manifold surface\n"
  "                   (Polygon_mesh_processing, or an Alpha_wrap_3 envelope)\n"
  "  --frames FILE    use this frame field (one line per cell: 3x3 matrix row by row,\n"
  "                   columns U V W) instead of computing one; needs a tet-mesh INPUT\n"
  "  --diffusion-steps N  diffusion-and-projection steps of the frame field (default 16;\n"
  "                   0 = linear solve and smoothing only)\n"
  "  --resmoothing M  frame re-smoothing after the correction: gauss-seidel (default)\n"
  "                   or gauss-newton (the paper's penalty and Euler-angle solves)\n"
  "  --stop-after S   stop after stage S: tets, field, singularities, correction, map, hexes\n"
  "  --threads N      worker threads (default 1; results do not depend on N)\n"
  "  --max-memory M   memory the run may use, in MiB (default: what the machine has\n"
  "                   available); an input estimated to need more is refused up front\n"
  "  --quiet          no progress lines\n"
  "  -h, --help       this help\n"
  "\n"
  "Exit status: 0 success, 2 bad input or options, 3 no valid hex mesh (see the report).\n";

struct Bad_argument
{
  std::string message;
};

double parse_real(const std::string& opt, const char* value)
{
  if(!value) throw Bad_argument{opt + " needs a value"};
  double x;
  const char* end = value + std::char_traits<char>::length(value);
  auto r = std::from_chars(value, end, x);
  if(r.ec != std::errc() || r.ptr != end || !std::isfinite(x))
    throw Bad_argument{opt + ": '" + value + "' is not a number"};
  return x;
}

long parse_integer(const std::string& opt, const char* value)
{
  if(!value) throw Bad_argument{opt + " needs a value"};
  long x;
  const char* end = value + std::char_traits<char>::length(value);
  auto r = std::from_chars(value, end, x);
  if(r.ec != std::errc() || r.ptr != end) throw Bad_argument{opt + ": '" + value + "' is not an integer"};
  return x;
}

bool file_exists(const std::string& f)
{
  struct stat st;
  return ::stat(f.c_str(), &st) == 0;
}

std::string default_input()
{
  const std::string local = "data/fandisk.off";
  if(file_exists(local)) return local;
#ifdef HEXAHEDRAL_MESHING_DATA_DIR
  const std::string installed = std::string(HEXAHEDRAL_MESHING_DATA_DIR) + "/fandisk.off";
  if(file_exists(installed)) return installed;
#endif
  return local;
}

std::string default_prefix(const std::string& input)
{
  if(input.compare(0, 6, "shape:") == 0) return input.substr(6);
  return std::filesystem::path(input).stem().string();
}

} // namespace

int main(int argc, char** argv)
{
  std::string input, prefix, frames_file;
  HM::Pipeline_options options;
  bool quiet = false;
  try
  {
    for(int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      const char* next = (i + 1 < argc) ? argv[i + 1] : nullptr;
      if(a == "-h" || a == "--help") { std::cout << usage; return 0; }
      else if(a == "-o" || a == "--output")
      {
        if(!next) throw Bad_argument{a + " needs a value"};
        prefix = next; ++i;
      }
      else if(a == "--tet-size") { options.tetrahedralization.tet_size = parse_real(a, next); ++i; }
      else if(a == "--hex-size") { options.hex_size = parse_real(a, next); ++i; }
      else if(a == "--feature-angle") { options.tetrahedralization.feature_angle = parse_real(a, next); ++i; }
      else if(a == "--refine-surface")
      {
        options.tetrahedralization.refinement_angle = parse_real(a, next); ++i;
        if(!(options.tetrahedralization.refinement_angle >= 0 && options.tetrahedralization.refinement_angle < 180))
          throw Bad_argument{"--refine-surface must be in [0, 180) degrees"};
      }
      else if(a == "--repair") options.tetrahedralization.repair_surface = true;
      else if(a == "--frames")
      {
        if(!next) throw Bad_argument{a + " needs a value"};
        frames_file = next; ++i;
      }
      else if(a == "--quiet") quiet = true;
      else if(a == "--threads")
      {
        long n = parse_integer(a, next); ++i;
        if(n < 1 || n > 1024) throw Bad_argument{"--threads must be between 1 and 1024"};
        options.threads = int(n);
      }
      else if(a == "--diffusion-steps")
      {
        long n = parse_integer(a, next); ++i;
        if(n < 0 || n > 1000) throw Bad_argument{"--diffusion-steps must be between 0 and 1000"};
        options.frame_field.diffusion_steps = int(n);
      }
      else if(a == "--resmoothing")
      {
        if(!next) throw Bad_argument{a + " needs a value"};
        const std::string v = next; ++i;
        if(v == "gauss-newton") options.correction.resmoothing_method = HM::RESMOOTHING_GAUSS_NEWTON;
        else if(v == "gauss-seidel") options.correction.resmoothing_method = HM::RESMOOTHING_GAUSS_SEIDEL;
        else throw Bad_argument{"--resmoothing: unknown method '" + v + "' (gauss-newton, gauss-seidel)"};
      }
      else if(a == "--max-memory")
      {
        options.memory_limit_mb = parse_real(a, next); ++i;
        if(!(options.memory_limit_mb > 0)) throw Bad_argument{"--max-memory must be a positive number of MiB"};
      }
      else if(a == "--stop-after")
      {
        if(!next) throw Bad_argument{a + " needs a value"};
        std::string s = next; ++i;
        int found = -1;
        for(int k = 0; k < HM::NUMBER_OF_STAGES; ++k)
          if(s == HM::stage_name(HM::Stage(k))) found = k;
        if(found < 0)
          throw Bad_argument{"--stop-after: unknown stage '" + s + "' (tets, field, singularities, correction, map, hexes)"};
        options.stop_after = HM::Stage(found);
      }
      else if(!a.empty() && a[0] == '-' && a != "-")
        throw Bad_argument{"unknown option '" + a + "' (see --help)"};
      else if(input.empty()) input = a;
      else throw Bad_argument{"more than one input file ('" + input + "', '" + a + "')"};
    }
    if(!(options.tetrahedralization.tet_size > 0 && options.tetrahedralization.tet_size <= 1))
      throw Bad_argument{"--tet-size must be in (0, 1]"};
    if(!(options.hex_size > 0 && options.hex_size <= 1)) throw Bad_argument{"--hex-size must be in (0, 1]"};
    if(!(options.tetrahedralization.feature_angle > 0 && options.tetrahedralization.feature_angle < 180))
      throw Bad_argument{"--feature-angle must be in (0, 180)"};
  }
  catch(const Bad_argument& e)
  {
    std::cerr << "hexmesh: " << e.message << "\n";
    return 2;
  }
  if(input.empty()) input = default_input();
  if(prefix.empty()) prefix = default_prefix(input);

#ifdef CGAL_LINKED_WITH_TBB
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, std::size_t(options.threads));
#else
  if(options.threads > 1 && !quiet)
    std::cerr << "hexmesh: built without TBB, --threads " << options.threads << " runs sequentially\n";
#endif
  if(!quiet)
    options.progress = [](const std::string& stage, double seconds, const std::string& summary) {
      std::printf("hexmesh: %-14s %8.2f s  %s\n", stage.c_str(), seconds, summary.c_str());
      std::fflush(stdout);
    };

  // the input read here and meshed by the one call (hexmesh_input.h); `r` holds what the
  // stages produced, for the files below
  HM::Pipeline_result r;
  try
  {
    HM::Hexmesh_input in = HM::read_hexmesh_input(input, options.tetrahedralization.feature_angle, options.memory_limit_mb);
    if(!frames_file.empty()) HM::read_hexmesh_frames(in, frames_file, options);
    r = HM::run_pipeline(in, options);
  }
  catch(const HM::Error& e)
  {
    std::cerr << "hexmesh: " << e.what() << "\n";
    return 2;
  }
  catch(const std::bad_alloc&)
  {
    std::cerr << "hexmesh: " << input << ": out of memory while reading it (the input is too large for this machine)\n";
    return 2;
  }
  if(HM::is_input_error(r.code))
  {
    // bad input: a clear message, and nothing written
    std::cerr << "hexmesh: " << (r.report.errors.empty() ? "bad input" : r.report.errors.front()) << "\n";
    return 2;
  }
  int status = (r.code == HM::SUCCESS) ? 0 : 3;
  try
  {
    const std::filesystem::path dir = std::filesystem::path(prefix).parent_path();
    if(!dir.empty()) std::filesystem::create_directories(dir);
    if(r.completed >= HM::STAGE_TETS) HM::IO::write_tetrahedral_mesh(prefix + ".tets.mesh", r.tets);
    if(r.completed >= HM::STAGE_CORRECTION)
      HM::IO::write_singularity_graph(prefix + ".singularities.vtk", r.tets,
                                      {{&r.singularities_before, 0}, {&r.singularities_after, 1}});
    else if(r.completed >= HM::STAGE_SINGULARITIES)
      HM::IO::write_singularity_graph(prefix + ".singularities.vtk", r.tets, {{&r.singularities_before, 0}});
    if(!r.map.parameters.empty() && (options.stop_after == HM::STAGE_MAP || r.code == HM::MAP_FAILED))
      HM::IO::write_integer_grid_map(prefix + ".map.vtk", r.tets, r.map);
    if(r.report.valid) // an invalid hex mesh is not written: exit 3 and the report say why
    {
      HM::IO::write_hex_mesh(prefix + ".hex.mesh", r.hexes);
      HM::IO::write_hex_mesh(prefix + ".hex.vtk", r.hexes);
    }
    HM::internal::write_file_atomically(prefix + ".report.json", r.report.to_json());
  }
  catch(const std::exception& e)
  {
    std::cerr << "hexmesh: cannot write the output: " << e.what() << "\n";
    return 3;
  }
  for(const std::string& w : r.report.warnings)
    if(!quiet) std::cerr << "hexmesh: warning: " << w << "\n";
  if(status != 0)
    std::cerr << "hexmesh: " << (r.report.errors.empty() ? "failed" : r.report.errors.front())
              << " (report: " << prefix << ".report.json)\n";
  else if(!quiet)
    std::printf("hexmesh: report written to %s.report.json\n", prefix.c_str());
  return status;
}
