// Pores as an OpenVDB narrow-band level set (see include/hotspot/adapters/levelset.h).
//
// Spheres centred in z = 0 give the exact circle signed distance on that
// slice, so the 2D voxelizer samples one slice; a 3D pore model later uses
// the same grid. ParticlesToLevelSet ignores particles under Rmin voxels
// (1.5 by default) and, silently, over Rmax voxels (100 by default: a pore
// over 50 cells across at the default supersampling, which then vanished
// from the slab), and leaves the interior unsigned, hence the radius
// check, Rmax set above the largest pore, the two counts checked, and the
// explicit signedFloodFill. OpenVDB rejects transforms with
// voxel sizes near 1e-8, so the grid works in voxel units (voxel = 1) and
// this file converts to and from metres; the exported file is in micrometres.
// Reference: K. Museth, "VDB: High-resolution sparse volumes with dynamic
// topology", ACM Trans. Graph. 32 (2013) 27; OpenVDB tools/ParticlesToLevelSet.h.

#include "hotspot/adapters/levelset.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/ParticlesToLevelSet.h>
#include <openvdb/tools/SignedFloodFill.h>

#include <exception>
#include <vector>

namespace
{

constexpr double half_band_voxels = 3.0;

// The particle list interface ParticlesToLevelSet expects.
struct DiskList {
    using PosType = openvdb::Vec3R;
    std::vector<openvdb::Vec3R> pos;
    std::vector<double> rad;
    size_t size() const { return pos.size(); }
    void getPos(size_t n, openvdb::Vec3R &p) const { p = pos[n]; }
    void getPosRad(size_t n, openvdb::Vec3R &p, openvdb::Real &r) const
    {
        p = pos[n];
        r = rad[n];
    }
};

} // namespace

struct hs_levelset {
    openvdb::FloatGrid::Ptr grid;
    double voxel; // metres per voxel
};

extern "C" hs_status hs_levelset_build(const double *xyr, size_t n, double voxel, double width,
                                       int periodic_x, hs_levelset **out, hs_error *err)
{
    *out = nullptr;
    try {
        openvdb::initialize();
        const double band = half_band_voxels;
        DiskList disks;
        disks.pos.reserve(n);
        disks.rad.reserve(n);
        double r_max = 1.5;
        for (size_t k = 0; k < n; ++k) {
            const double x = xyr[3 * k] / voxel, y = xyr[3 * k + 1] / voxel;
            const double r = xyr[3 * k + 2] / voxel, w = width / voxel;
            if (r < 1.5)
                return hs_fail(err, HS_ERUN,
                               "levelset: pore %zu has radius %.3g m, under 1.5 voxels of %.3g m",
                               k, r * voxel, voxel);
            r_max = r > r_max ? r : r_max;
            disks.pos.emplace_back(x, y, 0.0);
            disks.rad.push_back(r);
            if (periodic_x && x - r - band < 0.0) {
                disks.pos.emplace_back(x + w, y, 0.0);
                disks.rad.push_back(r);
            }
            if (periodic_x && x + r + band > w) {
                disks.pos.emplace_back(x - w, y, 0.0);
                disks.rad.push_back(r);
            }
        }
        auto grid = openvdb::createLevelSet<openvdb::FloatGrid>(1.0, half_band_voxels);
        grid->setName("pores");
        openvdb::tools::ParticlesToLevelSet<openvdb::FloatGrid> raster(*grid);
        raster.setRmin(1.5);
        raster.setRmax(2.0 * r_max);
        raster.rasterizeSpheres(disks);
        raster.finalize(true);
        if (raster.getMinCount() > 0)
            return hs_fail(err, HS_ERUN, "levelset: OpenVDB dropped %zu pores under Rmin",
                           raster.getMinCount());
        if (raster.getMaxCount() > 0)
            return hs_fail(err, HS_ERUN,
                           "levelset: OpenVDB dropped %zu pores over Rmax (%.4g voxels)",
                           raster.getMaxCount(), raster.getRmax());
        openvdb::tools::signedFloodFill(grid->tree());
        *out = new hs_levelset{grid, voxel};
        return HS_OK;
    } catch (const std::exception &e) {
        return hs_fail(err, HS_ERUN, "levelset: OpenVDB failed: %s", e.what());
    } catch (...) {
        return hs_fail(err, HS_ERUN, "levelset: OpenVDB failed");
    }
}

extern "C" void hs_levelset_sample(const hs_levelset *ls, long i0, long j0, size_t ni, size_t nj,
                                   double *phi)
{
    auto acc = ls->grid->getConstAccessor();
    for (size_t j = 0; j < nj; ++j)
        for (size_t i = 0; i < ni; ++i) {
            const openvdb::Coord c(static_cast<int>(i0 + static_cast<long>(i)),
                                   static_cast<int>(j0 + static_cast<long>(j)), 0);
            phi[j * ni + i] = ls->voxel * static_cast<double>(acc.getValue(c));
        }
}

extern "C" size_t hs_levelset_active_voxels(const hs_levelset *ls)
{
    return static_cast<size_t>(ls->grid->activeVoxelCount());
}

extern "C" hs_status hs_levelset_write_vdb(const hs_levelset *ls, const char *path, hs_error *err)
{
    try {
        openvdb::FloatGrid::Ptr out = ls->grid->deepCopy();
        out->setTransform(openvdb::math::Transform::createLinearTransform(ls->voxel * 1e6));
        out->insertMeta("length_unit", openvdb::StringMetadata("um"));
        openvdb::io::File file(path);
        openvdb::GridPtrVec grids{out};
        file.write(grids);
        file.close();
        return HS_OK;
    } catch (const std::exception &e) {
        return hs_fail(err, HS_ERUN, "levelset: cannot write %s: %s", path, e.what());
    } catch (...) {
        return hs_fail(err, HS_ERUN, "levelset: cannot write %s", path);
    }
}

extern "C" void hs_levelset_free(hs_levelset *ls)
{
    delete ls;
}

extern "C" const char *hs_openvdb_version(void)
{
    return openvdb::getLibraryVersionString();
}
