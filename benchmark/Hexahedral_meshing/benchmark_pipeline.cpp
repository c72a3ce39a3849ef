// benchmark_pipeline: runs the pipeline on the bundled models at three tet sizes and prints
// one table row per run: model, tets, seconds per stage, peak memory.
//
//   benchmark_pipeline [--data DIR] [--stop-after STAGE] [--sizes a,b,c] [--models m1,m2,...]
//
// Each run is a child process, so that its peak resident memory (getrusage of the child)
// belongs to that run alone.  Stages that do not exist yet end the run; the table shows
// what did run.  Speed targets live here, never in the tests.

#include <CGAL/Hexahedral_meshing/pipeline.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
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
  bool ok = false;
  long tets = 0;
  double seconds[HM::NUMBER_OF_STAGES] = {};
  int stages_done = 0;
  double mesh3 = 0, optimisation = 0;
  long peak_kb = 0;
  std::string error;
};

// runs one configuration in a child process; the child sends back one line of numbers
Run run_one(const std::string& input, const std::string& model, double size, bool repair, HM::Stage stop)
{
  Run r;
  r.model = model;
  r.size = size;
  int fd[2];
  if(pipe(fd) != 0) { r.error = "pipe failed"; return r; }
  pid_t pid = fork();
  if(pid == 0)
  {
    close(fd[0]);
    HM::Pipeline_options o;
    o.tetrahedralization.tet_size = size;
    o.tetrahedralization.repair_surface = repair;
    o.stop_after = stop;
    HM::Pipeline_result res = HM::run_pipeline(input, o);
    std::ostringstream s;
    s.precision(6);
    s << (res.completed >= 0 ? res.report.tets.value_or(0) : 0) << " " << res.report.stages.size();
    for(const auto& st : res.report.stages) s << " " << st.second;
    double m3 = 0, opt = 0;
    for(const auto& d : res.report.details)
    {
      if(d.first == "mesh_3_seconds") m3 = d.second;
      if(d.first == "mesh_3_optimisation_seconds") opt = d.second;
    }
    s << " " << m3 << " " << opt << "\n";
    s << (res.report.errors.empty() ? std::string("-") : res.report.errors.front()) << "\n";
    const std::string msg = s.str();
    if(write(fd[1], msg.data(), msg.size()) < 0) _exit(2);
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  std::string msg;
  char buf[4096];
  ssize_t n;
  while((n = read(fd[0], buf, sizeof(buf))) > 0) msg.append(buf, std::size_t(n));
  close(fd[0]);
  int status = 0;
  struct rusage ru;
  wait4(pid, &status, 0, &ru);
  r.peak_kb = ru.ru_maxrss;
  std::istringstream in(msg);
  std::size_t ns = 0;
  if(!(in >> r.tets >> ns)) { r.error = "the run crashed"; return r; }
  for(std::size_t i = 0; i < ns && i < std::size_t(HM::NUMBER_OF_STAGES); ++i) in >> r.seconds[i];
  r.stages_done = int(ns);
  in >> r.mesh3 >> r.optimisation;
  in.ignore();
  std::getline(in, r.error);
  r.ok = (r.error == "-");
  return r;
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
    else
    {
      std::cerr << "usage: benchmark_pipeline [--data DIR] [--models a,b] [--sizes 0.03,0.015] [--stop-after STAGE]\n";
      return 2;
    }
  }
  std::printf("%-14s %7s %9s", "model", "tet_size", "tets");
  for(int k = 0; k <= int(stop); ++k) std::printf(" %13s", (std::string(HM::stage_name(HM::Stage(k))) + "_s").c_str());
  std::printf(" %9s %9s %9s  %s\n", "mesh3_s", "optim_s", "peak_MB", "status");
  for(const std::string& m : models)
    for(double size : sizes)
    {
      const bool analytic = m.compare(0, 6, "shape:") == 0;
      const std::string input = analytic ? m : data + "/" + m + ".off";
      Run r = run_one(input, analytic ? m.substr(6) : m, size, m == "elk", stop);
      std::printf("%-14s %7.3f %9ld", r.model.c_str(), r.size, r.tets);
      for(int k = 0; k <= int(stop); ++k)
      {
        if(k < r.stages_done) std::printf(" %13.2f", r.seconds[k]);
        else std::printf(" %13s", "-");
      }
      std::printf(" %9.2f %9.2f %9.1f  %s\n", r.mesh3, r.optimisation, r.peak_kb / 1024.0,
                  r.ok ? "ok" : r.error.c_str());
      std::fflush(stdout);
    }
  return 0;
}
