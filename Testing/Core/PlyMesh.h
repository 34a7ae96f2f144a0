// SPDX-License-Identifier: BSD-3-Clause
// A minimal binary little-endian PLY reader (float x, y, z; uchar/int face
// lists) so the core tests can load the bundled poses without VTK.
#ifndef imorph_PlyMesh_h
#define imorph_PlyMesh_h

#include "MeshTypes.h"

#include <cstdint>
#include <fstream>
#include <sstream>

namespace imorph
{
struct PlyMesh
{
  Points X;
  Triangles Cells;
};

inline PlyMesh ReadPly(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw std::runtime_error("cannot open " + path);
  }
  std::string line;
  long nv = -1, nf = -1;
  while (std::getline(in, line))
  {
    std::istringstream words(line);
    std::string w, kind;
    words >> w;
    if (w == "element")
    {
      long count;
      words >> kind >> count;
      (kind == "vertex" ? nv : nf) = count;
    }
    else if (w == "format" && line.find("binary_little_endian") == std::string::npos)
    {
      throw std::runtime_error(path + ": only binary little-endian PLY is supported");
    }
    else if (w == "end_header")
    {
      break;
    }
  }
  PlyMesh mesh;
  mesh.X.resize(3, nv);
  for (long i = 0; i < nv; ++i)
  {
    float p[3];
    in.read(reinterpret_cast<char*>(p), sizeof(p));
    mesh.X.col(i) = Vec3(p[0], p[1], p[2]);
  }
  mesh.Cells.resize(nf);
  for (long f = 0; f < nf; ++f)
  {
    std::uint8_t k = 0;
    in.read(reinterpret_cast<char*>(&k), 1);
    std::int32_t idx[3];
    if (k != 3)
    {
      throw std::runtime_error(path + ": face " + std::to_string(f) + " is not a triangle");
    }
    in.read(reinterpret_cast<char*>(idx), sizeof(idx));
    mesh.Cells[f] = { idx[0], idx[1], idx[2] };
  }
  if (!in)
  {
    throw std::runtime_error(path + ": truncated");
  }
  return mesh;
}
}

#endif
