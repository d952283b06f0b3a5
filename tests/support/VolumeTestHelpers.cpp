#include "VolumeTestHelpers.h"

#include <QString>
#include <QtTest>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>

#include "io/volume/VolumeFileReader.h"
#include "model/Diagnostics.h"
#include "model/LoadError.h"

namespace diaphane::test {

std::vector<unsigned char> toBytes(const std::string& s) { return {s.begin(), s.end()}; }

void writeFile(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string writeHeaderAndBody(const std::string& path, const std::string& header,
                               const std::vector<unsigned char>& body) {
  std::vector<unsigned char> bytes = toBytes(header);
  bytes.insert(bytes.end(), body.begin(), body.end());
  writeFile(path, bytes);
  return path;
}

std::vector<unsigned char> rampBytes(bool bigEndian, int components) {
  std::vector<unsigned char> out;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i)
        for (int c = 0; c < components; ++c) {
          const auto v = static_cast<std::uint16_t>(c == 0 ? i + 10 * j + 100 * k : 999);
          const auto hi = static_cast<unsigned char>(v >> 8);
          const auto lo = static_cast<unsigned char>(v & 0xFF);
          out.push_back(bigEndian ? hi : lo);
          out.push_back(bigEndian ? lo : hi);
        }
  return out;
}

void checkRamp(const Volume& v) {
  QCOMPARE(v.dimensions(), glm::ivec3(4, 3, 2));
  QCOMPARE(v.at(0, 0, 0), std::int16_t{0});
  QCOMPARE(v.at(3, 0, 0), std::int16_t{3});
  QCOMPARE(v.at(0, 2, 0), std::int16_t{20});
  QCOMPARE(v.at(1, 2, 1), std::int16_t{121});
  QCOMPARE(v.voxels()[4], std::int16_t{10});
  QCOMPARE(v.voxels()[12], std::int16_t{100});
}

void compareMatrix(const glm::dmat4& actual, const glm::dmat4& expected, double tolerance) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (std::abs(actual[c][r] - expected[c][r]) > tolerance) {
        QFAIL(qPrintable(QString("matrix[col %1][row %2] = %3, expected %4")
                             .arg(c)
                             .arg(r)
                             .arg(actual[c][r], 0, 'g', 12)
                             .arg(expected[c][r], 0, 'g', 12)));
      }
    }
  }
}

void expectLoadError(const std::string& file, DiagnosticCode code, const std::string& messagePart) {
  Diagnostics d;
  const auto start = std::chrono::steady_clock::now();
  try {
    (void)VolumeFileReader::read(file, d);
    QFAIL("no LoadError");
  } catch (const LoadError& error) {
    QCOMPARE(codeName(error.diagnostic().code), codeName(code));
    QVERIFY(std::string(error.what()).find(messagePart) != std::string::npos);
  }
  QVERIFY(std::chrono::steady_clock::now() - start < std::chrono::seconds(1));
}

}  // namespace diaphane::test
