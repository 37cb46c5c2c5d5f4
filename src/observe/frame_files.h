#pragma once
// The file formats of particle frames, written without a VTK library: VTK XML PolyData (.vtp, data
// inline as base64 binary with a UInt64 byte-count header, as VTK's own writers do), the ParaView
// time-series index (.pvd), and a LAMMPS text dump that OVITO reads. Pure functions of the data.

#include <cstdint>
#include <string>
#include <vector>

namespace shaker {

/// One array of point data: Float64 or Int32 values, `components` per point.
struct VtpArray {
  std::string name;
  int components = 1;
  std::vector<double> f64;        ///< used when `int32` is empty
  std::vector<std::int32_t> int32;
};

/// A .vtp of points (x, y, 0) with point data; `lines` (pairs of point indices) draw segments
/// (the container), none for particles (each point is a vertex).
std::string vtp_polydata(const std::vector<double>& x, const std::vector<double>& y, const std::vector<VtpArray>& arrays,
                         const std::vector<std::pair<int, int>>& lines = {});

/// A .pvd collection: one dataset per (time, file).
std::string pvd_collection(const std::vector<std::pair<double, std::string>>& frames);

/// One frame of a LAMMPS dump: ITEM: TIMESTEP / NUMBER OF ATOMS / BOX BOUNDS / ATOMS id radius x y vx vy omegaz.
std::string lammps_dump_frame(long timestep, const std::vector<double>& box, const std::vector<std::int32_t>& id,
                              const std::vector<double>& radius, const std::vector<double>& x,
                              const std::vector<double>& y, const std::vector<double>& vx,
                              const std::vector<double>& vy, const std::vector<double>& omega);

/// RFC 4648 base64 of `bytes`.
std::string base64(const std::string& bytes);

}  // namespace shaker
