#include "plot_run.hpp"

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "windpitch/config_path.hpp"
#include "run_program.hpp"

namespace windpitch::services {

int plot_run(const std::string& dir, const std::string& compare_dir) {
  const char* tool = std::getenv("WINDPITCH_PLOT_TOOL");
  std::vector<std::string> args{WINDPITCH_PLOT_PYTHON,
                                tool != nullptr ? tool : installed_data("plot/windpitch_plot.py", WINDPITCH_PLOT_TOOL), dir};
  if (!compare_dir.empty()) args.insert(args.end(), {"--compare", compare_dir});
  const int status = run_program(args);
  if (status != 0) std::fprintf(stderr, "windpitch: plotting %s failed (%d); the run's files are written\n", dir.c_str(), status);
  return status;
}

}  // namespace windpitch::services
