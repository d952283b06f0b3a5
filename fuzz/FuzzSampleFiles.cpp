#include "FuzzSampleFiles.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace diaphane {
namespace {

constexpr int kNx = 4;
constexpr int kNy = 3;
constexpr int kNz = 2;
constexpr int kVoxels = kNx * kNy * kNz;

template <typename T>
void append(std::string& bytes, T value, bool bigEndian = false) {
  std::array<char, sizeof(T)> raw{};
  std::memcpy(raw.data(), &value, sizeof(T));
  if (bigEndian) std::reverse(raw.begin(), raw.end());
  bytes.append(raw.data(), raw.size());
}

template <typename T>
void put(std::string& bytes, std::size_t offset, T value, bool bigEndian = false) {
  std::string raw;
  append(raw, value, bigEndian);
  bytes.replace(offset, raw.size(), raw);
}

// gzip (windowBits 31) or zlib (15) stream of `bytes`.
std::string deflateBytes(const std::string& bytes, bool gzip) {
  z_stream stream{};
  if (deflateInit2(&stream, Z_BEST_COMPRESSION, Z_DEFLATED, gzip ? 31 : 15, 8,
                   Z_DEFAULT_STRATEGY) != Z_OK) {
    throw std::runtime_error("deflateInit2 failed");
  }
  std::string out(deflateBound(&stream, static_cast<uLong>(bytes.size())) + 32, '\0');
  // NOLINTBEGIN(cppcoreguidelines-pro-type-reinterpret-cast): zlib's byte pointers
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  stream.avail_in = static_cast<uInt>(bytes.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  // NOLINTEND(cppcoreguidelines-pro-type-reinterpret-cast)
  stream.avail_out = static_cast<uInt>(out.size());
  const int result = deflate(&stream, Z_FINISH);
  out.resize(stream.total_out);
  deflateEnd(&stream);
  if (result != Z_STREAM_END) throw std::runtime_error("deflate failed");
  return out;
}

// int16 ramp; labels 0..2 for label maps.
std::string voxelBytes(bool bigEndian, bool labels) {
  std::string bytes;
  for (int i = 0; i < kVoxels; ++i) {
    append<std::int16_t>(bytes, static_cast<std::int16_t>(labels ? i % 3 : i * 100 - 1000),
                         bigEndian);
  }
  return bytes;
}

// NIfTI-1, 352 bytes of header and extension flag, then int16 voxels.
std::string nifti1(bool bigEndian, bool sform, bool labels) {
  std::string h(352, '\0');
  put<std::int32_t>(h, 0, 348, bigEndian);
  put<std::int16_t>(h, 40, 3, bigEndian);  // dim[0]
  put<std::int16_t>(h, 42, kNx, bigEndian);
  put<std::int16_t>(h, 44, kNy, bigEndian);
  put<std::int16_t>(h, 46, kNz, bigEndian);
  for (int i = 4; i < 8; ++i)
    put<std::int16_t>(h, 40 + 2 * static_cast<std::size_t>(i), 1, bigEndian);
  put<std::int16_t>(h, 70, 4, bigEndian);   // datatype int16
  put<std::int16_t>(h, 72, 16, bigEndian);  // bitpix
  put<float>(h, 76, -1.0F, bigEndian);      // pixdim[0] = qfac
  put<float>(h, 80, 0.8F, bigEndian);
  put<float>(h, 84, 0.9F, bigEndian);
  put<float>(h, 88, 2.5F, bigEndian);
  put<float>(h, 108, 352.0F, bigEndian);                // vox_offset
  put<float>(h, 112, 1.0F, bigEndian);                  // scl_slope
  put<std::int16_t>(h, 252, sform ? 0 : 1, bigEndian);  // qform_code
  put<std::int16_t>(h, 254, sform ? 2 : 0, bigEndian);  // sform_code
  put<float>(h, 256, 0.0F, bigEndian);                  // quatern_b
  put<float>(h, 260, 0.0F, bigEndian);
  put<float>(h, 264, 1.0F, bigEndian);
  put<float>(h, 268, 10.0F, bigEndian);  // qoffset
  put<float>(h, 272, -20.0F, bigEndian);
  put<float>(h, 276, 30.0F, bigEndian);
  const std::array<float, 12> srow{0.8F, 0.0F,   0.1F, 10.0F, 0.0F, 0.9F,
                                   0.0F, -20.0F, 0.0F, 0.0F,  2.5F, 30.0F};
  for (std::size_t i = 0; i < srow.size(); ++i) put<float>(h, 280 + 4 * i, srow[i], bigEndian);
  h.replace(344, 4, "n+1\0", 4);
  return h + voxelBytes(bigEndian, labels);
}

// NIfTI-2, 544 bytes of header and extension flag, then float32 voxels.
std::string nifti2() {
  std::string h(544, '\0');
  put<std::int32_t>(h, 0, 540);
  h.replace(4, 8, "n+2\0\r\n\032\n", 8);
  put<std::int16_t>(h, 12, 16);  // datatype float32
  put<std::int16_t>(h, 14, 32);  // bitpix
  put<std::int64_t>(h, 16, 3);
  put<std::int64_t>(h, 24, kNx);
  put<std::int64_t>(h, 32, kNy);
  put<std::int64_t>(h, 40, kNz);
  for (std::size_t i = 0; i < 8; ++i) put<double>(h, 104 + 8 * i, 1.0);
  put<std::int64_t>(h, 168, 544);  // vox_offset
  put<double>(h, 176, 2.0);        // scl_slope
  put<double>(h, 184, -5.0);       // scl_inter
  put<std::int32_t>(h, 344, 1);    // qform_code
  std::string data;
  for (int i = 0; i < kVoxels; ++i) append<float>(data, static_cast<float>(i) * 1.5F);
  return h + data;
}

std::string nrrdHeader(const std::string& type, const std::string& encoding,
                       const std::string& extra) {
  return "NRRD0004\n# generated for fuzzing\ntype: " + type +
         "\ndimension: 3\nspace: right-anterior-superior\n"
         "sizes: 4 3 2\nspace directions: (0.8,0,0) (0,0.9,0) (0,0.1,2.5)\nkinds: domain domain "
         "domain\n"
         "endian: little\nencoding: " +
         encoding + "\nspace origin: (10,-20,30)\n" + extra + "\n";
}

std::string nrrdAscii() {
  std::string text = nrrdHeader("short", "ascii", "");
  for (int i = 0; i < kVoxels; ++i)
    text += std::to_string(i * 7 - 50) + (i % kNx == kNx - 1 ? "\n" : " ");
  return text;
}

std::string segNrrd() {
  const std::string header =
      "NRRD0004\ntype: unsigned char\ndimension: 4\nspace: left-posterior-superior\nsizes: 2 4 3 "
      "2\n"
      "space directions: none (1,0,0) (0,1,0) (0,0,1)\nkinds: list domain domain domain\nencoding: "
      "raw\n"
      "space origin: (0,0,0)\nSegment0_ID:=Segment_1\nSegment0_Name:=liver\nSegment0_Color:=0.8 "
      "0.4 0.3\n"
      "Segment0_LabelValue:=1\nSegment0_Layer:=0\nSegment0_Terminology:=Segmentation category and "
      "type - 3D "
      "Slicer General Anatomy list~SCT^123037004^Anatomical Structure~SCT^10200004^Liver~^^~~^^\n"
      "Segment1_Name:=spleen\nSegment1_Color:=0.6 0.4 "
      "0.6\nSegment1_LabelValue:=2\nSegment1_Layer:=1\n\n";
  std::string data;
  for (int i = 0; i < 2 * kVoxels; ++i) data.push_back(static_cast<char>(i % 3));
  return header + data;
}

std::string mhaHeader(const std::string& extra) {
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n" +
         extra +
         "TransformMatrix = 1 0 0 0 0.9 0.1 0 -0.1 0.9\nOffset = 10 -20 30\nElementSpacing = 0.8 "
         "0.9 2.5\n"
         "DimSize = 4 3 2\nModality = MET_MOD_CT\nElementType = MET_SHORT\nElementDataFile = "
         "LOCAL\n";
}

// A unit cube: 8 corners, 12 triangles (counter-clockwise seen from outside).
constexpr std::array<std::array<float, 3>, 8> kCorners{{{0, 0, 0},
                                                        {10, 0, 0},
                                                        {0, 20, 0},
                                                        {10, 20, 0},
                                                        {0, 0, 30},
                                                        {10, 0, 30},
                                                        {0, 20, 30},
                                                        {10, 20, 30}}};
constexpr std::array<std::array<int, 3>, 12> kTriangles{{{0, 2, 3},
                                                         {0, 3, 1},
                                                         {4, 5, 7},
                                                         {4, 7, 6},
                                                         {0, 1, 5},
                                                         {0, 5, 4},
                                                         {2, 6, 7},
                                                         {2, 7, 3},
                                                         {0, 4, 6},
                                                         {0, 6, 2},
                                                         {1, 3, 7},
                                                         {1, 7, 5}}};

std::string corner(int i) {
  const auto& c = kCorners[static_cast<std::size_t>(i)];
  return std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]);
}

std::string stlAscii() {
  std::string text = "solid cube SPACE=RAS\n";
  for (const auto& t : kTriangles) {
    text += "facet normal 0 0 0\nouter loop\n";
    for (const int v : t) text += "vertex " + corner(v) + "\n";
    text += "endloop\nendfacet\n";
  }
  return text + "endsolid cube\n";
}

std::string stlBinary(const std::string& header) {
  std::string bytes = header;
  bytes.resize(80, ' ');
  append<std::uint32_t>(bytes, static_cast<std::uint32_t>(kTriangles.size()));
  for (const auto& t : kTriangles) {
    for (int i = 0; i < 3; ++i) append<float>(bytes, 0.0F);
    for (const int v : t) {
      for (const float x : kCorners[static_cast<std::size_t>(v)]) append<float>(bytes, x);
    }
    append<std::uint16_t>(bytes, 0);
  }
  return bytes;
}

std::string plyHeader(const std::string& format, bool normals) {
  return "ply\nformat " + format +
         " 1.0\ncomment SPACE=RAS\nelement vertex 8\nproperty float x\n"
         "property float y\nproperty float z\n" +
         std::string(normals ? "property float nx\nproperty float ny\nproperty float nz\n" : "") +
         "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string plyAscii(bool normals) {
  std::string text = plyHeader("ascii", normals);
  for (int i = 0; i < 8; ++i) text += corner(i) + (normals ? " 0 0 1\n" : "\n");
  for (const auto& t : kTriangles)
    text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
            "\n";
  return text;
}

std::string plyBinary(bool bigEndian) {
  std::string bytes = plyHeader(bigEndian ? "binary_big_endian" : "binary_little_endian", false);
  for (const auto& c : kCorners) {
    for (const float x : c) append<float>(bytes, x, bigEndian);
  }
  for (const auto& t : kTriangles) {
    bytes.push_back(3);
    for (const int v : t) append<std::int32_t>(bytes, v, bigEndian);
  }
  return bytes;
}

std::string vtkPoints() {
  std::string text = "POINTS 8 float\n";
  for (int i = 0; i < 8; ++i) text += corner(i) + "\n";
  return text;
}

std::string vtkTriangles() {
  std::string text = vtkPoints() + "POLYGONS 12 48\n";
  for (const auto& t : kTriangles)
    text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
            "\n";
  return "# vtk DataFile Version 3.0\ncube SPACE=RAS\nASCII\nDATASET POLYDATA\n" + text +
         "POINT_DATA 8\nNORMALS Normals float\n" + [] {
           std::string normals;
           for (int i = 0; i < 8; ++i) normals += "0 0 1\n";
           return normals;
         }();
}

std::string vtkStripsAndQuads() {
  return "# vtk DataFile Version 5.1\nquads and a strip\nASCII\nDATASET POLYDATA\n" + vtkPoints() +
         "POLYGONS 3 8\nOFFSETS vtktypeint64\n0 4 8\nCONNECTIVITY vtktypeint64\n0 2 3 1\n4 5 7 6\n"
         "TRIANGLE_STRIPS 2 4\nOFFSETS vtktypeint64\n0 4\nCONNECTIVITY vtktypeint64\n0 1 4 5\n";
}

std::string vtkBinary() {
  std::string bytes =
      "# vtk DataFile Version 3.0\nbinary cube\nBINARY\nDATASET POLYDATA\nPOINTS 8 float\n";
  for (const auto& c : kCorners) {
    for (const float x : c) append<float>(bytes, x, true);
  }
  bytes += "\nPOLYGONS 12 48\n";
  for (const auto& t : kTriangles) {
    append<std::int32_t>(bytes, 3, true);
    for (const int v : t) append<std::int32_t>(bytes, v, true);
  }
  return bytes + "\n";
}

std::string objText(bool quads) {
  std::string text = "# SPACE=RAS\no cube\n";
  for (int i = 0; i < 8; ++i) text += "v " + corner(i) + "\n";
  text += "vn 0 0 1\nvt 0 0\n";
  if (quads) return text + "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  for (const auto& t : kTriangles) {
    text += "f";
    for (const int v : t) text += " " + std::to_string(v + 1) + "/1/1";
    text += "\n";
  }
  return text;
}

std::string caseJson(bool full) {
  std::string text =
      "{\n  \"format\": \"diaphane-case\",\n  \"version\": 1,\n  \"name\": \"fuzz seed\",\n"
      "  \"volume\": { \"path\": \"tiny.nrrd\", \"series\": \"\" },\n  \"segments\": [\n"
      "    { \"name\": \"Box\", \"source\": { \"kind\": \"mesh\", \"path\": \"box.stl\", "
      "\"space\": \"RAS\" },\n"
      "      \"terminology\": \"SCT:10200004\", \"color\": [0.8, 0.5, 0.4], \"opacity\": 1.0, "
      "\"visible\": true },\n"
      "    { \"name\": \"Obj\", \"source\": { \"kind\": \"mesh\", \"path\": \"box.obj\" },\n"
      "      \"color\": [0.2, 0.5, 0.4], \"opacity\": 0.5, \"visible\": false },\n"
      "    { \"name\": \"Label\", \"source\": { \"kind\": \"label\", \"path\": \"labels.nii.gz\", "
      "\"label\": 1 },\n"
      "      \"color\": [0.6, 0.4, 0.6], \"opacity\": 0.5, \"visible\": true },\n"
      "    { \"name\": \"Mask\", \"source\": { \"kind\": \"mask\", \"path\": \"labels.nii.gz\" },\n"
      "      \"color\": [0.6, 0.4, 0.6], \"opacity\": 0.5, \"visible\": true }\n  ]";
  if (!full) return text + "\n}\n";
  return text +
         ",\n  \"visualState\": {\n    \"windowing\": { \"level\": 40.0, \"width\": 400.0 },\n"
         "    \"renderMode\": \"hybrid\",\n"
         "    \"colorAdjustment\": { \"hue\": 10.0, \"saturation\": 1.0, \"brightness\": 0.0, "
         "\"contrast\": 1.0 },\n"
         "    \"transferFunction\": { \"enabled\": true, \"unitDistance\": 1.0, "
         "\"greyscaleOpacity\": 0.05,\n"
         "      \"points\": [ { \"hu\": -200.0, \"rgba\": [0, 0, 0, 0] }, { \"hu\": 40.0, "
         "\"rgba\": [0.8, 0.4, 0.3, 0.03] } ] },\n"
         "    \"roi\": { \"enabled\": true, \"shape\": \"sphere\", \"center\": [1, 2, 3], "
         "\"halfSize\": [6, 4, 5],\n"
         "      \"rotation\": [0, 0, 15], \"clipMeshes\": false },\n"
         "    \"gradientShading\": true,\n    \"background\": [0, 0, 0],\n"
         "    \"camera\": { \"position\": [0, -600, 0], \"focalPoint\": [0, 0, 0], \"viewUp\": [0, "
         "0, 1], \"viewAngle\": 30.0 },\n"
         "    \"cameraBookmarks\": [ { \"name\": \"front\", \"camera\": { \"position\": [0, -600, "
         "0], \"focalPoint\": [0, 0, 0],"
         " \"viewUp\": [0, 0, 1], \"viewAngle\": 30.0 } } ]\n  }\n}\n";
}

}  // namespace

std::map<std::string, FuzzSampleFiles::Files> FuzzSampleFiles::seedsByTarget() {
  const std::string niftiLe = nifti1(false, true, false);
  return {
      {"fuzz_nifti",
       {{"sform-le.nii", niftiLe},
        {"qform-be.nii", nifti1(true, false, false)},
        {"nifti2-float.nii", nifti2()},
        {"sform-le.nii.gz", deflateBytes(niftiLe, true)}}},
      {"fuzz_nrrd",
       {{"raw.nrrd", nrrdHeader("short", "raw", "") + voxelBytes(false, false)},
        {"gzip.nrrd",
         nrrdHeader("int16", "gzip", "") + deflateBytes(voxelBytes(false, false), true)},
        {"ascii.nrrd", nrrdAscii()},
        {"byteskip.nrrd",
         nrrdHeader("short", "raw", "byte skip: -1\nline skip: 0") + voxelBytes(false, false)},
        {"labels.seg.nrrd", segNrrd()}}},
      {"fuzz_metaimage",
       {{"raw.mha", mhaHeader("") + voxelBytes(false, false)},
        {"zlib.mha",
         mhaHeader("CompressedData = True\n") + deflateBytes(voxelBytes(false, false), false)},
        {"msb.mha",
         "ObjectType = Image\nNDims = 3\nBinaryDataByteOrderMSB = True\nDimSize = 4 3 2\n"
         "ElementSpacing = 1 1 1\nElementType = MET_SHORT\nElementDataFile = LOCAL\n" +
             voxelBytes(true, false)}}},
      {"fuzz_mesh_stl",
       {{"ascii.stl", stlAscii()},
        {"binary.stl", stlBinary("binary cube")},
        {"binary-solid-ras.stl", stlBinary("solid SPACE=RAS")}}},
      {"fuzz_mesh_ply",
       {{"ascii.ply", plyAscii(false)},
        {"ascii-normals.ply", plyAscii(true)},
        {"binary-le.ply", plyBinary(false)},
        {"binary-be.ply", plyBinary(true)}}},
      {"fuzz_mesh_vtk",
       {{"ascii.vtk", vtkTriangles()},
        {"v51-strips.vtk", vtkStripsAndQuads()},
        {"binary.vtk", vtkBinary()}}},
      {"fuzz_mesh_obj", {{"triangles.obj", objText(false)}, {"quads.obj", objText(true)}}},
      {"fuzz_case_file",
       {{"minimal.diaphane.json", caseJson(false)}, {"full.diaphane.json", caseJson(true)}}},
  };
}

FuzzSampleFiles::Files FuzzSampleFiles::caseSources() {
  return {{"box.stl", stlAscii()},
          {"box.obj", objText(true)},
          {"tiny.nrrd", nrrdHeader("short", "raw", "") + voxelBytes(false, false)},
          {"labels.nii.gz", deflateBytes(nifti1(false, true, true), true)}};
}

}  // namespace diaphane
