// A minimal check macro for the package tests: reports every failed check with its file,
// line and expression (and optional values), keeps going, and makes main() fail.
#ifndef HEXAHEDRAL_MESHING_TEST_SUPPORT_H
#define HEXAHEDRAL_MESHING_TEST_SUPPORT_H

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace hm_test {
inline int& failures() { static int n = 0; return n; }
inline int& checks() { static int n = 0; return n; }
inline void report(bool ok, const char* expr, const char* file, int line, const std::string& extra = "")
{
  ++checks();
  if(ok) return;
  ++failures();
  std::cerr << file << ":" << line << ": CHECK FAILED: " << expr;
  if(!extra.empty()) std::cerr << "  [" << extra << "]";
  std::cerr << std::endl;
}
template <typename A, typename B>
std::string values(const A& a, const B& b)
{
  std::ostringstream s;
  s.precision(17);
  s << a << " vs " << b;
  return s.str();
}
inline int finish(const char* name)
{
  std::cout << name << ": " << checks() << " checks, " << failures() << " failures" << std::endl;
  return failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
} // namespace hm_test

#define HM_CHECK(c) hm_test::report(bool(c), #c, __FILE__, __LINE__)
// each operand is evaluated exactly once
#define HM_CHECK_EQ(a, b)                                                                          \
  do {                                                                                             \
    const auto& hm_a_ = (a);                                                                       \
    const auto& hm_b_ = (b);                                                                       \
    hm_test::report(hm_a_ == hm_b_, #a " == " #b, __FILE__, __LINE__, hm_test::values(hm_a_, hm_b_)); \
  } while(0)
#define HM_CHECK_NEAR(a, b, tol)                                                                   \
  do {                                                                                             \
    const double hm_a_ = double(a), hm_b_ = double(b);                                             \
    hm_test::report(std::abs(hm_a_ - hm_b_) <= (tol), #a " ~= " #b, __FILE__, __LINE__,             \
                    hm_test::values(hm_a_, hm_b_));                                                 \
  } while(0)
// the statement must throw CGAL::Hexahedral_meshing::Error with the given code
#define HM_CHECK_THROWS(stmt, expected_code)                                                        \
  do {                                                                                             \
    bool thrown_ = false;                                                                          \
    std::string what_;                                                                             \
    try { stmt; } catch(const CGAL::Hexahedral_meshing::Error& e_) {                               \
      thrown_ = (e_.code() == (expected_code)); what_ = e_.what();                                 \
      if(!thrown_) what_ = std::string("wrong code ") + std::to_string(int(e_.code())) + ": " + what_; \
    }                                                                                              \
    hm_test::report(thrown_, "throws " #expected_code ": " #stmt, __FILE__, __LINE__, what_);        \
  } while(0)

#endif
