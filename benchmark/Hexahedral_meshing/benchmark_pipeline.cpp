// benchmark_pipeline: runs the pipeline on the bundled models at three tet sizes and prints
// one table row per run: model, tets, seconds per stage, peak memory, and the shares of the
// whole run taken by the feature curves and by the sizes from the shape (their field and
// its queries during Mesh_3).
//
//   benchmark_pipeline [--data DIR] [--stop-after STAGE] [--sizes a,b,c] [--models m1,m2,...]
//                      [--resmoothing gauss-newton|gauss-seidel]
//
// Each run is a child process, so that its peak resident memory (getrusage of the child)
// belongs to that run alone.  Stages that do not exist yet end the run; the table shows
// what did run.  Speed targets live here, never in the tests.

#include "hexmesh_input.h"

#include <CGAL/Hexahedral_meshing/pipeline.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace HM = CGAL::Hexahedral_meshing;

namespace {

std::vector<std::string> split(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while(std::getline(ss, item, ',')) if(!item.empty()) out.push_back(item);
  return out;
}

struct Run
{
  std::string model;
  double size;
  std::string report; // the run's JSON report
  long peak_kb = 0;
  bool crashed = false;
};

// runs one configuration in a child process, which sends back its JSON report
Run run_one(const std::string& input, const std::string& model, double size, bool repair, HM::Stage stop,
            HM::Resmoothing_method resmoothing)
{
  Run r;
  r.model = model;
  r.size = size;
  int fd[2];
  if(pipe(fd) != 0) { r.crashed = true; return r; }
  pid_t pid = fork();
  if(pid == 0)
  {
    close(fd[0]);
    HM::Pipeline_options o;
    o.tetrahedralization.tet_size = size;
    o.tetrahedralization.repair_surface = repair;
    o.stop_after = stop;
    o.correction.resmoothing_method = resmoothing;
    std::string msg;
    try
    {
      msg = HM::run_pipeline(HM::read_hexmesh_input(input, o.tetrahedralization.feature_angle), o).report.to_json();
    }
    catch(const HM::Error& e)
    {
      HM::Report rep;
      rep.input = input;
      rep.errors.push_back(e.what());
      msg = rep.to_json();
    }
    std::size_t off = 0;
    while(off < msg.size())
    {
      ssize_t w = write(fd[1], msg.data() + off, msg.size() - off);
      if(w <= 0) _exit(2);
      off += std::size_t(w);
    }
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  char buf[4096];
  ssize_t n;
  while((n = read(fd[0], buf, sizeof(buf))) > 0) r.report.append(buf, std::size_t(n));
  close(fd[0]);
  int status = 0;
  struct rusage ru;
  wait4(pid, &status, 0, &ru);
  r.peak_kb = ru.ru_maxrss;
  r.crashed = !WIFEXITED(status) || WEXITSTATUS(status) != 0 || r.report.empty();
  return r;
}

// the number after "key": in a JSON text (NaN if absent or null)
double json_number(const std::string& json, const std::string& key, std::size_t from = 0)
{
  const std::string k = "\"" + key + "\": ";
  std::size_t p = json.find(k, from);
  if(p == std::string::npos) return std::nan("");
  const char* b = json.c_str() + p + k.size();
  char* e = nullptr;
  const double x = std::strtod(b, &e);
  return e == b ? std::nan("") : x;
}

double stage_seconds(const std::string& json, const std::string& stage)
{
  const std::size_t p = json.find("{\"name\": \"" + stage + "\"");
  return p == std::string::npos ? std::nan("") : json_number(json, "seconds", p);
}

std::string first_error(const std::string& json)
{
  const std::size_t p = json.find("\"errors\": [\"");
  if(p == std::string::npos) return "ok";
  const std::size_t b = p + 12, e = json.find('"', b);
  return json.substr(b, e - b);
}

} // namespace

int main(int argc, char** argv)
{
  std::string data = "data";
#ifdef HEXAHEDRAL_MESHING_DATA_DIR
  data = HEXAHEDRAL_MESHING_DATA_DIR;
#endif
  std::vector<std::string> models = {"fandisk", "sphere", "elk", "shape:torus"};
  std::vector<double> sizes = {0.03, 0.015, 0.01};
  HM::Stage stop = HM::STAGE_TETS;
  HM::Resmoothing_method resmoothing = HM::Correction_options().resmoothing_method;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if(a == "--data" && v) { data = v; ++i; }
    else if(a == "--models" && v) { models = split(v); ++i; }
    else if(a == "--sizes" && v)
    {
      sizes.clear();
      for(const std::string& s : split(v)) sizes.push_back(std::stod(s));
      ++i;
    }
    else if(a == "--stop-after" && v)
    {
      for(int k = 0; k < HM::NUMBER_OF_STAGES; ++k)
        if(std::string(v) == HM::stage_name(HM::Stage(k))) stop = HM::Stage(k);
      ++i;
    }
    else if(a == "--resmoothing" && v && (std::string(v) == "gauss-newton" || std::string(v) == "gauss-seidel"))
    {
      resmoothing = std::string(v) == "gauss-newton" ? HM::RESMOOTHING_GAUSS_NEWTON : HM::RESMOOTHING_GAUSS_SEIDEL;
      ++i;
    }
    else
    {
      std::cerr << "usage: benchmark_pipeline [--data DIR] [--models a,b] [--sizes 0.03,0.015] [--stop-after STAGE]"
                   " [--resmoothing gauss-newton|gauss-seidel]\n";
      return 2;
    }
  }
  std::printf("%-14s %7s %9s", "model", "tet_size", "tets");
  for(int k = 0; k <= int(stop); ++k) std::printf(" %8s", (std::string(HM::stage_name(HM::Stage(k))).substr(0, 6) + "_s").c_str());
  std::printf(" %8s %8s %8s", "peak_MB", "curves_%", "sizing_%");
  if(stop >= HM::STAGE_FIELD) std::printf(" %9s %8s %8s", "energy", "misal_av", "misal_mx");
  if(stop >= HM::STAGE_SINGULARITIES) std::printf(" %8s %6s %6s %6s %6s", "match_mx", "sing", "Comp", "Zz-in", "Zz-surf");
  if(stop >= HM::STAGE_CORRECTION) std::printf(" %7s %9s %7s %7s %9s", "fix_s", "resmoo_s", "ang_fix", "ang_rs", "E_rs");
  if(stop >= HM::STAGE_MAP)
    std::printf(" %8s %8s %6s %8s %8s %8s", "igm_s", "unknowns", "ints", "factor_s", "round_s", "flipped");
  if(stop >= HM::STAGE_HEXES) std::printf(" %7s %7s %7s %8s", "hexes", "sj_min", "sj_mean", "hausd_e3");
  std::printf("  status\n");
  for(const std::string& m : models)
    for(double size : sizes)
    {
      const bool analytic = m.compare(0, 6, "shape:") == 0;
      const std::string input = analytic ? m : data + "/" + m + ".off";
      const Run r = run_one(input, analytic ? m.substr(6) : m, size, m == "elk", stop, resmoothing);
      const std::string& j = r.report;
      std::printf("%-14s %7.3f %9.0f", r.model.c_str(), r.size, json_number(j, "tets"));
      double total = 0;
      for(int k = 0; k <= int(stop); ++k)
      {
        const double t = stage_seconds(j, HM::stage_name(HM::Stage(k)));
        std::printf(" %8.2f", t);
        if(t == t) total += t;
      }
      // a failed map has no stage entry, but its report has its time
      const std::size_t map_at = j.find("\"map\": {");
      if(stop >= HM::STAGE_MAP && !(stage_seconds(j, "map") >= 0) && map_at != std::string::npos)
        total += json_number(j, "seconds", map_at);
      // the shares of the run that the feature curves and the sizes from the shape take
      std::printf(" %8.1f %8.1f %8.1f", r.peak_kb / 1024.0, 100 * json_number(j, "feature_curve_seconds") / total,
                  100 * json_number(j, "tet_sizing_seconds") / total);
      if(stop >= HM::STAGE_FIELD)
        std::printf(" %9.5f %8.3f %8.1f", json_number(j, "field_energy"), json_number(j, "field_misalignment_mean_deg"),
                    json_number(j, "field_misalignment_max_deg"));
      if(stop >= HM::STAGE_SINGULARITIES)
      {
        const std::size_t p = j.find("\"singularities_before\"");
        std::printf(" %8.1f %6.0f %6.0f %6.0f %6.0f", json_number(j, "matched_angle_max_deg"),
                    json_number(j, "singular_edges", p), json_number(j, "compound", p), json_number(j, "zigzag_inner", p),
                    json_number(j, "zigzag_surface", p));
      }
      if(stop >= HM::STAGE_CORRECTION)
        std::printf(" %7.2f %9.2f %7.1f %7.1f %9.1f", json_number(j, "correction_fix_seconds"),
                    json_number(j, "correction_resmoothing_seconds"), json_number(j, "matched_angle_max_after_correction_deg"),
                    json_number(j, "matched_angle_max_after_resmoothing_deg"), json_number(j, "resmoothing_energy_after"));
      if(stop >= HM::STAGE_MAP)
      {
        // the map object is written even when the map has flipped cells (the stage then fails)
        const std::size_t p = j.find("\"map\": {");
        const bool has = p != std::string::npos;
        std::printf(" %8.2f %8.0f %6.0f %8.2f %8.2f %8.0f", has ? json_number(j, "seconds", p) : std::nan(""),
                    has ? json_number(j, "free_variables", p) : std::nan(""),
                    has ? json_number(j, "integer_variables", p) : std::nan(""), json_number(j, "map_factor_seconds"),
                    json_number(j, "map_rounding_seconds"), has ? json_number(j, "flipped_cells", p) : std::nan(""));
      }
      if(stop >= HM::STAGE_HEXES)
      {
        const std::size_t p = j.find("\"quality\": {");
        const bool has = p != std::string::npos;
        std::printf(" %7.0f %7.3f %7.3f %8.2f", json_number(j, "hexes"), has ? json_number(j, "sj_min", p) : std::nan(""),
                    has ? json_number(j, "sj_mean", p) : std::nan(""),
                    has ? 1e3 * json_number(j, "hausdorff_rel", p) : std::nan(""));
      }
      std::printf("  %s\n", r.crashed ? "crashed" : first_error(j).c_str());
      std::fflush(stdout);
    }
  return 0;
}
