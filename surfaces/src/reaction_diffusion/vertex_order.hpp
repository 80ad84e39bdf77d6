#pragma once
// Internal: a locality-preserving order of a sparse operator's cells (reverse Cuthill-McKee),
// so that a row's neighbours sit close together in memory.

#include <vector>

#include <Eigen/SparseCore>

namespace texgen::surfaces::rd::detail {

/// The reverse Cuthill-McKee order of the graph whose edges are the off-diagonal entries of
/// `stiffness` (symmetric pattern assumed): order[k] = the cell placed k-th. Each connected
/// component starts from a pseudo-peripheral cell (repeated breadth-first search from a cell
/// of lowest degree); neighbours are visited by increasing degree, then index. Deterministic.
std::vector<int> reverse_cuthill_mckee(
    const Eigen::SparseMatrix<double, Eigen::RowMajor>& stiffness);

}  // namespace texgen::surfaces::rd::detail
