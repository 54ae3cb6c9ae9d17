// Plot output shared by the examples: data tables written as text files and
// PNGs drawn by gnuplot, when gnuplot is installed. Examples stay runnable
// without it: a missing gnuplot is reported once and the example still solves
// and checks its answer. Header-only so that each example remains a single
// program to build.

#ifndef PROXNLP_EXAMPLES_PLOTTING_H_
#define PROXNLP_EXAMPLES_PLOTTING_H_

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace proxnlp::examples {

/// True when a gnuplot executable is on the PATH.
inline bool GnuplotAvailable() {
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

/// Writes rows of numbers as a whitespace-separated table with a '#' header
/// line, the format gnuplot reads. Returns false if the file cannot be
/// written.
inline bool WriteTable(const std::string& path, const std::string& header,
                       const std::vector<std::vector<double>>& rows) {
  std::ofstream out(path);
  if (!out) {
    std::cerr << "cannot write " << path << "\n";
    return false;
  }
  out.precision(10);
  out << "# " << header << "\n";
  for (const std::vector<double>& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      out << (i == 0 ? "" : " ") << row[i];
    }
    out << "\n";
  }
  return static_cast<bool>(out);
}

/// Writes `script` to <directory>/<name>.gnuplot and runs gnuplot on it with
/// <directory> as its working directory, so the script names its data files
/// and its PNG output relative to it. Returns true when gnuplot ran
/// successfully; prints why not otherwise (gnuplot missing is not an error
/// of the example: the caller goes on).
inline bool RunGnuplot(const std::string& directory, const std::string& name,
                       const std::string& script) {
  if (!GnuplotAvailable()) {
    std::cout << "gnuplot not found: " << name
              << " plot not drawn (apt-get install gnuplot-nox); the data "
                 "files are in "
              << directory << "\n";
    return false;
  }
  const std::string script_path = directory + "/" + name + ".gnuplot";
  {
    std::ofstream out(script_path);
    if (!out) {
      std::cerr << "cannot write " << script_path << "\n";
      return false;
    }
    out << script;
  }
  const std::string command =
      "cd '" + directory + "' && gnuplot '" + name + ".gnuplot'";
  if (std::system(command.c_str()) != 0) {
    std::cerr << "gnuplot failed on " << script_path << "\n";
    return false;
  }
  std::cout << "wrote the plot of " << script_path << "\n";
  return true;
}

}  // namespace proxnlp::examples

#endif  // PROXNLP_EXAMPLES_PLOTTING_H_
