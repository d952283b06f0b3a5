#pragma once
// Helpers shared by the volume reader tests (NIfTI, NRRD, MetaImage, VTI): file writing, the
// 4 x 3 x 2 int16 ramp (value(i,j,k) = i + 10 j + 100 k), matrix comparison and the check that
// a read fails with a given LoadError code, names the file and fails fast. The checks use
// QCOMPARE/QVERIFY/QFAIL, so a failure returns from the helper and is recorded for the test.
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "model/Diagnostic.h"
#include "model/Volume.h"

namespace diaphane::test {

[[nodiscard]] std::vector<unsigned char> toBytes(const std::string& s);

// Writes the bytes (or the text) to path, replacing what was there.
void writeFile(const std::string& path, const std::vector<unsigned char>& bytes);
void writeFile(const std::string& path, const std::string& text);
// Writes header then body to path and returns path.
std::string writeHeaderAndBody(const std::string& path, const std::string& header,
                               const std::vector<unsigned char>& body);

// value(i,j,k) = i + 10 j + 100 k as int16 over 4 x 3 x 2, i fastest, in the given byte order;
// components > 1 interleaves extra components with the value 999.
[[nodiscard]] std::vector<unsigned char> rampBytes(bool bigEndian, int components = 1);
// Checks dimensions 4 x 3 x 2 and sample voxels of the ramp above.
void checkRamp(const Volume& v);

// Fails at the first element (column-major) that differs by more than tolerance.
void compareMatrix(const glm::dmat4& actual, const glm::dmat4& expected, double tolerance);

// VolumeFileReader::read(file) must throw LoadError with the given code, its message must
// contain messagePart, and the failure must come within 1 s.
void expectLoadError(const std::string& file, DiagnosticCode code, const std::string& messagePart);

}  // namespace diaphane::test
