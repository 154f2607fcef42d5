// gnuplot rendering of LinePlot and DiscPlot.
#include "output/plot.hpp"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>

#include "base/atomic_file.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

// Runs `script` (which writes `png` in `dir`) and moves the PNG to `path`.
void render(const std::filesystem::path& dir, const std::string& script, const std::filesystem::path& path) {
  {
    std::ofstream gp(dir / "plot.gp");
    gp << script;
  }
  const std::string cmd = "gnuplot " + quoted((dir / "plot.gp").string()) + " 2>" + quoted((dir / "err.txt").string());
  const int rc = std::system(cmd.c_str());
  const auto png = dir / "plot.png";
  if (rc != 0 || !std::filesystem::exists(png)) {
    std::ifstream err(dir / "err.txt");
    const std::string msg((std::istreambuf_iterator<char>(err)), {});
    throw Error(path.string(),
                "gnuplot failed (is gnuplot-nox installed? scripts/install-deps.sh installs it): " + msg);
  }
  std::ifstream in(png, std::ios::binary);
  write_file_atomically(path, [&](std::ostream& os) { os << in.rdbuf(); });
}

struct TempDir {
  std::filesystem::path dir;
  TempDir() {
    std::random_device rd;
    dir = std::filesystem::temp_directory_path() /
          ("tpdnet-plot-" + std::to_string(::getpid()) + "-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

std::string header(const std::filesystem::path& dir, const std::string& title) {
  return "set terminal pngcairo size 960,640 enhanced font 'Sans,11'\nset output " +
         quoted((dir / "plot.png").string()) + "\nset title " + quoted(title) +
         " noenhanced\nset grid\nset key below\n";
}

}  // namespace

void write_line_plot_png(const LinePlot& plot, const std::filesystem::path& path) {
  TempDir tmp;
  std::string script = header(tmp.dir, plot.title);
  script += "set xlabel " + quoted(plot.x_label) + "\nset ylabel " + quoted(plot.y_label) + "\n";
  if (plot.x_tight) script += "set autoscale xfix\n";
  if (plot.log_x) script += "set logscale x\nset format x '10^{%L}'\n";
  if (plot.log_y)
    script += "set logscale y\n";
  else if (plot.y_from_zero)
    script += "set yrange [0:*]\n";
  std::string cmd = "plot ";
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    std::string name = std::to_string(k);
    name += ".txt";
    const auto file = tmp.dir / name;
    std::ofstream data(file);
    for (const auto& [x, y] : plot.series[k].points) data << num(x) << ' ' << num(y) << '\n';
    if (k > 0) cmd += ", ";
    cmd += quoted(file.string());
    cmd += " using 1:2 with " + plot.series[k].style + " title " + quoted(plot.series[k].title) + " noenhanced";
  }
  if (plot.series.empty()) throw Error(path.string(), "a plot needs at least one series");
  render(tmp.dir, script + cmd + "\n", path);
}

void write_disc_plot_png(const DiscPlot& plot, const std::filesystem::path& path) {
  TempDir tmp;
  const auto file = tmp.dir / "discs.txt";
  {
    std::ofstream data(file);
    for (const auto& d : plot.discs)
      data << num(d[0]) << ' ' << num(d[1]) << ' ' << num(d[2]) << ' ' << num(d[3]) << '\n';
  }
  std::string script = header(tmp.dir, plot.title);
  script += "set size ratio -1\nset xlabel " + quoted(plot.x_label) + "\nset ylabel " + quoted(plot.y_label) +
            "\nset cblabel " + quoted(plot.colour_label) +
            "\nset palette rgb 33,13,10\nset style fill solid 1.0 noborder\n"
            "unset key\nplot " +
            quoted(file.string()) + " using 1:2:3:4 with circles lc palette\n";
  render(tmp.dir, script, path);
}

}  // namespace tpdnet
