// gfortran output formats, checked against lines of the original SPHysics files.
#include "sph/io/sphysics_format.hpp"

#include <catch2/catch_test_macros.hpp>

using namespace intusph::sphysics;

TEST_CASE("list-directed REAL*4 matches gfortran", "[sphysics][format][quick]") {
  CHECK(list_real4(2.0f) == "   2.00000000    ");
  CHECK(list_real4(280285.719f) == "   280285.719    ");
  CHECK(list_real4(0.3f) == "  0.300000012    ");
  CHECK(list_real4(0.0f) == "   0.00000000    ");
  CHECK(list_real4(-1.0f) == "  -1.00000000    ");
  CHECK(list_real4(1.0e-4f) == "   9.99999975E-05");
  CHECK(list_real4(0.01f) == "   9.99999978E-03");
  CHECK(list_real4(0.1f) == "  0.100000001    ");
  CHECK(list_real4(3.90322953e-02f) == "   3.90322953E-02");
}

TEST_CASE("list-directed INTEGER, es13.7 and e16.8 match gfortran", "[sphysics][format][quick]") {
  CHECK(list_int(5) == "           5");
  CHECK(list_int(5123) == "        5123");
  CHECK(es13_7(0.03) == "3.0000000E-02");
  CHECK(es13_7(0.0) == "0.0000000E+00");
  CHECK(e16_8(0.045) == "  0.45000000E-01");
  CHECK(e16_8(-0.015) == " -0.15000000E-01");
  CHECK(e16_8(0.0) == "  0.00000000E+00");
  CHECK(e16_8(static_cast<double>(0.45f)) == "  0.44999999E+00");
  CHECK(e16_8(1009.6416) == "  0.10096416E+04");
}
