/*---------------------------------------------------------------------------*\
  rockIceFoam: ngfColumn

Description
    Writing a steady column profile as CSV and HDF5. Each file is written
    under a temporary name and renamed into place only when complete, so an
    error never leaves a half-written file behind.

    HDF5 layout: one 1-D double dataset per column under /profile
    (z, zOverH, u, uOverSqrtGH, G, gammaDot, I, Ci, mu1bar, mu2bar, P) and
    the run's metadata as string attributes of the root group.

    Batch HDF5 layout (ngfColumn -batch): one group per column, named as
    in the batch dictionary, holding the same datasets (none when the
    column has no steady state) and the column's metadata as string
    attributes; the batch's metadata as attributes of the root group.

\*---------------------------------------------------------------------------*/

#ifndef ngfColumn_columnOutput_H
#define ngfColumn_columnOutput_H

#include "inclinedColumn.H"

#include <string>
#include <utility>
#include <vector>

namespace ngfColumn
{

using metadata = std::vector<std::pair<std::string, std::string>>;

//- Named columns of a profile, in output order
struct profileTable
{
    std::vector<std::string> names;
    std::vector<const Eigen::VectorXd*> columns;
    Eigen::VectorXd zOverH, uOverSqrtGH;

    profileTable(const granularCore::columnResult& r, double H, double g);
};

//- Write CSV (a '#' header with the metadata, then one row per node).
//  Returns false with a message in error on failure.
bool writeCSV
(
    const std::string& path,
    const profileTable& t,
    const metadata& meta,
    std::string& error
);

//- Write HDF5 (see above). Returns false with a message on failure.
bool writeHDF5
(
    const std::string& path,
    const profileTable& t,
    const metadata& meta,
    std::string& error
);

//- One column of a batch: its group name, profile (null: nothing but the
//  metadata, e.g. no steady state) and metadata
struct batchGroup
{
    std::string name;
    const profileTable* table;
    metadata meta;
};

//- Write the batch HDF5 file (see above). Returns false with a message on
//  failure.
bool writeBatchHDF5
(
    const std::string& path,
    const std::vector<batchGroup>& groups,
    const metadata& meta,
    std::string& error
);

} // End namespace ngfColumn

#endif
