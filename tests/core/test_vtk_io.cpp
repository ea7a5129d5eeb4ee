// The VTK XML frames round trip: what write_vtu writes (ASCII and appended raw binary; Float64,
// Float32, UInt8), read_vtu reads back, and it also reads the inline base64 layout VTK itself
// writes (the byte count and the values as two base64 blocks).
#include "mfstab/io/vtk_reader.hpp"
#include "mfstab/io/vtk_writer.hpp"
#include "mfstab/types.hpp"

#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

using namespace mfstab;

namespace {

struct Sample {
  std::vector<Eigen::Vector3d> points;
  VtkField F{"F", 9, {}}, rate{"rate", 1, {}, VtkType::float32},
      code{"code", 1, {}, VtkType::uint8};
};

Sample sample(std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Sample s;
  for (std::size_t p = 0; p < n; ++p) {
    s.points.emplace_back(u(rng), u(rng), 1e-3 * u(rng));
    for (int c = 0; c < 9; ++c)
      s.F.values.push_back(std::exp(20.0 * u(rng)) * u(rng)); // magnitudes e^-20 ... e^20
    s.rate.values.push_back(1e5 * u(rng));
    s.code.values.push_back(double(p % 4));
  }
  return s;
}

// An independent base64 encoder (bit by bit), for VTK's own inline layout.
std::string base64(const std::string& bytes) {
  const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bits;
  for (unsigned char c : bytes)
    for (int b = 7; b >= 0; --b)
      bits.push_back(((c >> b) & 1) ? '1' : '0');
  while (bits.size() % 6)
    bits.push_back('0');
  std::string out;
  for (std::size_t i = 0; i < bits.size(); i += 6)
    out.push_back(digits[std::stoi(bits.substr(i, 6), nullptr, 2)]);
  while (out.size() % 4)
    out.push_back('=');
  return out;
}

} // namespace

TEST_CASE("VTK frames round trip exactly in binary and to 12 digits in ASCII", "[vtk]") {
  const std::string dir = test::temp_dir("vtk_io");
  std::filesystem::create_directories(dir);
  const Sample s = sample(257); // an odd count: the byte blocks do not end on word boundaries
  for (const bool binary : {true, false}) {
    const std::string path = dir + (binary ? "/binary.vtu" : "/ascii.vtu");
    write_vtu(path, s.points, {s.F, s.rate, s.code}, {{"legend_1", 1.0}}, VtuEncoding{binary});
    const VtuFrame f = read_vtu(path);
    REQUIRE(f.points.size() == s.points.size());
    const auto& F = f.field("F", 9);
    const auto& rate = f.field("rate", 1);
    const auto& code = f.field("code", 1);
    for (std::size_t i = 0; i < F.size(); ++i) {
      if (binary)
        REQUIRE(F[i] == s.F.values[i]);
      else
        REQUIRE(std::abs(F[i] - s.F.values[i]) <= 1e-11 * std::abs(s.F.values[i]));
    }
    for (std::size_t p = 0; p < s.points.size(); ++p) {
      REQUIRE(code[p] == s.code.values[p]);
      // stored as Float32: exactly its float in binary, and that float again from 12 digits
      if (binary) REQUIRE(rate[p] == double(float(s.rate.values[p])));
      REQUIRE(float(rate[p]) == float(s.rate.values[p]));
      if (binary) REQUIRE(f.points[p] == s.points[p]);
      REQUIRE((f.points[p] - s.points[p]).norm() <= 1e-11);
    }
    // only what is asked for (the points always)
    const VtuFrame only = read_vtu(path, {"code"});
    CHECK(only.fields.size() == 1);
    CHECK(only.fields.count("code") == 1);
  }
  // binary is smaller: 8 bytes per Float64 against up to 19 characters
  CHECK(std::filesystem::file_size(dir + "/binary.vtu") * 3 <
        std::filesystem::file_size(dir + "/ascii.vtu") * 2);
  std::filesystem::remove_all(dir);
}

TEST_CASE("read_vtu reads VTK's inline base64 with the byte count as its own block", "[vtk]") {
  const std::string dir = test::temp_dir("vtk_base64");
  std::filesystem::create_directories(dir);
  const std::vector<double> values{1.5, -2.25, 1e-300, 3.0, 0.1, 7.0};
  std::string raw(values.size() * 8, '\0');
  std::memcpy(raw.data(), values.data(), raw.size());
  const std::uint32_t count = std::uint32_t(raw.size());
  const std::string header(reinterpret_cast<const char*>(&count), 4);
  const std::string path = dir + "/vtk.vtu";
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
                         "byte_order=\"LittleEndian\" header_type=\"UInt32\">\n<UnstructuredGrid>"
                         "<Piece NumberOfPoints=\"2\" NumberOfCells=\"0\"><PointData>"
                         "<DataArray type=\"Float64\" Name=\"v\" NumberOfComponents=\"3\" "
                         "format=\"binary\">\n  "
                      << base64(header) << base64(raw)
                      << "\n</DataArray></PointData><Points><DataArray type=\"Float64\" "
                         "NumberOfComponents=\"3\" format=\"binary\">"
                      << base64(header + raw)
                      << "</DataArray></Points></Piece></UnstructuredGrid></VTKFile>\n";
  const VtuFrame f = read_vtu(path);
  CHECK(f.field("v", 3) == values);
  CHECK(f.points[1] == Eigen::Vector3d(3.0, 0.1, 7.0));
  std::filesystem::remove_all(dir);
}

TEST_CASE("read_vtu names the file and the array of a broken binary frame", "[vtk]") {
  const std::string dir = test::temp_dir("vtk_broken");
  std::filesystem::create_directories(dir);
  const Sample s = sample(10);
  const std::string path = dir + "/f.vtu";
  write_vtu(path, s.points, {s.F}, {}, VtuEncoding{true});
  std::string bytes = test::slurp(path);
  // cut the file inside the appended block: the last arrays lose their bytes
  const std::string cut = dir + "/cut.vtu";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.find("_") + 200);
  CHECK_THROWS_AS(read_vtu(cut), InvalidInput);
  CHECK_THROWS_WITH(read_vtu(cut), Catch::Contains("cut.vtu"));
  // an offset beyond the data
  std::string far = bytes;
  const auto at = far.find("offset=\"0\"");
  REQUIRE(at != std::string::npos);
  far.replace(at, 10, "offset=\"99999999\"");
  std::ofstream(dir + "/far.vtu", std::ios::binary) << far;
  CHECK_THROWS_WITH(read_vtu(dir + "/far.vtu"), Catch::Contains("outside the appended data"));
  // a code that does not fit in a byte is refused when writing
  VtkField bad{"code", 1, std::vector<double>(10, 256.0), VtkType::uint8};
  CHECK_THROWS_AS(write_vtu(dir + "/bad.vtu", s.points, {bad}, {}, VtuEncoding{true}),
                  std::invalid_argument);
  std::filesystem::remove_all(dir);
}
