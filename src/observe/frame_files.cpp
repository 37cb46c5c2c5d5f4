#include "observe/frame_files.h"

#include <cstdio>
#include <cstring>

namespace shaker {
namespace {

template <class T>
std::string raw_bytes(const std::vector<T>& v) {
  std::string s(v.size() * sizeof(T), '\0');
  if (!v.empty()) std::memcpy(s.data(), v.data(), s.size());
  return s;
}

// Inline binary: the byte count (UInt64) and the data, each base64-encoded on its own.
template <class T>
std::string inline_binary(const std::vector<T>& v) {
  const std::uint64_t n = v.size() * sizeof(T);
  std::string header(sizeof n, '\0');
  std::memcpy(header.data(), &n, sizeof n);
  return base64(header) + base64(raw_bytes(v));
}

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

}  // namespace

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += t[v >> 18], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += t[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = static_cast<unsigned char>(in[i]) << 16;
    out += t[v >> 18], out += t[(v >> 12) & 63], out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
    out += t[v >> 18], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += '=';
  }
  return out;
}

std::string vtp_polydata(const std::vector<double>& x, const std::vector<double>& y, const std::vector<VtpArray>& arrays,
                         const std::vector<std::pair<int, int>>& lines) {
  const std::size_t n = x.size();
  std::vector<double> points;
  points.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i) points.insert(points.end(), {x[i], y[i], 0.0});
  std::string s =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n<PolyData>\n<Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfVerts=\"" +
      std::to_string(lines.empty() ? n : 0) + "\" NumberOfLines=\"" + std::to_string(lines.size()) +
      "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n<PointData>\n";
  for (const VtpArray& a : arrays) {
    const bool i32 = !a.int32.empty() || a.f64.empty();
    s += "<DataArray type=\"" + std::string(i32 ? "Int32" : "Float64") + "\" Name=\"" + a.name +
         "\" NumberOfComponents=\"" + std::to_string(a.components) + "\" format=\"binary\">" +
         (i32 ? inline_binary(a.int32) : inline_binary(a.f64)) + "</DataArray>\n";
  }
  s += "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">" +
       inline_binary(points) + "</DataArray>\n</Points>\n";
  // Cells: a vertex per particle, or the container's segments.
  std::vector<std::int64_t> conn, offsets;
  if (lines.empty()) {
    for (std::size_t i = 0; i < n; ++i) conn.push_back(static_cast<std::int64_t>(i)), offsets.push_back(static_cast<std::int64_t>(i + 1));
  } else {
    for (std::size_t k = 0; k < lines.size(); ++k)
      conn.push_back(lines[k].first), conn.push_back(lines[k].second), offsets.push_back(static_cast<std::int64_t>(2 * k + 2));
  }
  const std::string cells = "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"binary\">" + inline_binary(conn) +
                            "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"binary\">" +
                            inline_binary(offsets) + "</DataArray>\n";
  s += lines.empty() ? "<Verts>\n" + cells + "</Verts>\n" : "<Lines>\n" + cells + "</Lines>\n";
  return s + "</Piece>\n</PolyData>\n</VTKFile>\n";
}

std::string pvd_collection(const std::vector<std::pair<double, std::string>>& frames) {
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n<Collection>\n";
  for (const auto& [t, file] : frames)
    s += "<DataSet timestep=\"" + num(t) + "\" group=\"\" part=\"0\" file=\"" + file + "\"/>\n";
  return s + "</Collection>\n</VTKFile>\n";
}

std::string lammps_dump_frame(long timestep, const std::vector<double>& box, const std::vector<std::int32_t>& id,
                              const std::vector<double>& radius, const std::vector<double>& x,
                              const std::vector<double>& y, const std::vector<double>& vx,
                              const std::vector<double>& vy, const std::vector<double>& omega) {
  std::string s = "ITEM: TIMESTEP\n" + std::to_string(timestep) + "\nITEM: NUMBER OF ATOMS\n" + std::to_string(id.size()) +
                  "\nITEM: BOX BOUNDS ff ff pp\n" + num(box[0]) + " " + num(box[1]) + "\n" + num(box[2]) + " " + num(box[3]) +
                  "\n" + num(-box[4]) + " " + num(box[4]) + "\nITEM: ATOMS id radius x y vx vy omegaz\n";
  for (std::size_t i = 0; i < id.size(); ++i)
    s += std::to_string(id[i]) + " " + num(radius[i]) + " " + num(x[i]) + " " + num(y[i]) + " " + num(vx[i]) + " " +
         num(vy[i]) + " " + num(omega[i]) + "\n";
  return s;
}

}  // namespace shaker
