#include "columnOutput.H"

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>

namespace ngfColumn
{

namespace
{

//- Rename a complete temporary file to its final name (removing it on
//  failure), so that readers never see a half-written file
bool moveIntoPlace(const std::string& tmp, const std::string& path, std::string& error)
{
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
    {
        error = "cannot rename " + tmp + " to " + path;
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

} // End anonymous namespace


profileTable::profileTable
(
    const granularCore::columnResult& r,
    double H,
    double g
)
:
    zOverH(r.z/H),
    uOverSqrtGH(r.u/std::sqrt(g*H))
{
    names =
    {
        "z", "zOverH", "u", "uOverSqrtGH", "G", "gammaDot", "I", "Ci",
        "mu1bar", "mu2bar", "P"
    };
    columns =
    {
        &r.z, &zOverH, &r.u, &uOverSqrtGH, &r.G, &r.gammaDot, &r.I, &r.Ci,
        &r.mu1, &r.mu2, &r.P
    };
}


bool writeCSV
(
    const std::string& path,
    const profileTable& t,
    const metadata& meta,
    std::string& error
)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream os(tmp);
        if (!os)
        {
            error = "cannot open " + tmp + " for writing";
            return false;
        }
        for (const auto& kv : meta)
        {
            os << "# " << kv.first << ": " << kv.second << '\n';
        }
        for (std::size_t c = 0; c < t.names.size(); ++c)
        {
            os << (c ? "," : "") << t.names[c];
        }
        os << '\n' << std::setprecision(10);
        const Eigen::Index n = t.columns.front()->size();
        for (Eigen::Index j = 0; j < n; ++j)
        {
            for (std::size_t c = 0; c < t.columns.size(); ++c)
            {
                os << (c ? "," : "") << (*t.columns[c])(j);
            }
            os << '\n';
        }
        if (!os.flush())
        {
            error = "write to " + tmp + " failed";
            std::remove(tmp.c_str());
            return false;
        }
    }
    return moveIntoPlace(tmp, path, error);
}


namespace
{

bool writeStringAttribute(hid_t loc, const std::string& name, const std::string& value)
{
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.size() ? value.size() : 1);
    H5Tset_strpad(type, H5T_STR_NULLTERM);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    bool ok = attr >= 0 && H5Awrite(attr, type, value.c_str()) >= 0;
    if (attr >= 0) H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    return ok;
}

} // End anonymous namespace


namespace
{

//- The datasets of a profile table under loc
bool writeDatasets(hid_t loc, const profileTable& t)
{
    bool ok = true;
    const hsize_t n = t.columns.front()->size();
    for (std::size_t c = 0; ok && c < t.columns.size(); ++c)
    {
        const hid_t space = H5Screate_simple(1, &n, nullptr);
        const hid_t set = H5Dcreate2
        (
            loc, t.names[c].c_str(), H5T_IEEE_F64LE, space,
            H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT
        );
        ok = set >= 0
          && H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.columns[c]->data()) >= 0;
        if (set >= 0) H5Dclose(set);
        H5Sclose(space);
    }
    return ok;
}


bool writeAttributes(hid_t loc, const metadata& meta)
{
    bool ok = true;
    for (const auto& kv : meta)
    {
        ok = ok && writeStringAttribute(loc, kv.first, kv.second);
    }
    return ok;
}

} // End anonymous namespace


bool writeHDF5
(
    const std::string& path,
    const profileTable& t,
    const metadata& meta,
    std::string& error
)
{
    // One group "profile" with no attributes of its own: the batch layout
    return writeBatchHDF5(path, {{"profile", &t, metadata()}}, meta, error);
}


bool writeBatchHDF5
(
    const std::string& path,
    const std::vector<batchGroup>& groups,
    const metadata& meta,
    std::string& error
)
{
    const std::string tmp = path + ".tmp";
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);   // errors reported here

    const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0)
    {
        error = "cannot create HDF5 file " + tmp;
        return false;
    }

    bool ok = writeAttributes(file, meta);
    for (std::size_t k = 0; ok && k < groups.size(); ++k)
    {
        const batchGroup& g = groups[k];
        const hid_t group = H5Gcreate2
        (
            file, g.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT
        );
        ok = group >= 0 && writeAttributes(group, g.meta)
          && (!g.table || writeDatasets(group, *g.table));
        if (group >= 0) H5Gclose(group);
    }
    ok = (H5Fclose(file) >= 0) && ok;

    if (!ok)
    {
        error = "writing HDF5 file " + tmp + " failed";
        std::remove(tmp.c_str());
        return false;
    }
    return moveIntoPlace(tmp, path, error);
}

} // End namespace ngfColumn
