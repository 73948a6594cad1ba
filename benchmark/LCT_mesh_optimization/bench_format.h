// Number formatting shared by the benchmark drivers' tables.
#ifndef LCT_BENCH_FORMAT_H
#define LCT_BENCH_FORMAT_H
#include <iomanip>
#include <sstream>
#include <string>

/// fixed-point with `prec` decimals
inline std::string fmt(double x, int prec)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << x;
  return os.str();
}

/// scientific with 3 decimals
inline std::string sci(double x)
{
  std::ostringstream os;
  os << std::scientific << std::setprecision(3) << x;
  return os.str();
}
#endif
