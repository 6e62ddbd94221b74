// NumPy arrays that take over a std::vector's buffer: the vector moves into a capsule that the
// array owns, so the samples are never copied (C order, as the core's row-major chunks).
#pragma once

#include <complex>
#include <utility>
#include <vector>

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <Eigen/Core>

namespace chainlab::python {

inline pybind11::array_t<double> adoptVector(std::vector<double>&& data,
                                             std::vector<pybind11::ssize_t> shape) {
    auto* owned = new std::vector<double>(std::move(data));
    pybind11::capsule owner(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
    return pybind11::array_t<double>(shape, owned->data(), owner);
}

inline pybind11::array_t<double> adoptVector(std::vector<double>&& data) {
    const auto size = static_cast<pybind11::ssize_t>(data.size());
    return adoptVector(std::move(data), {size});
}

// Rows of equal length (e.g. the core's shapes[k][i]) as one 2-D array (a copy: the rows are
// separate allocations).
inline pybind11::array_t<double> matrixFromRows(const std::vector<std::vector<double>>& rows) {
    const std::size_t columns = rows.empty() ? 0 : rows.front().size();
    std::vector<double> data;
    data.reserve(rows.size() * columns);
    for (const std::vector<double>& row : rows) data.insert(data.end(), row.begin(), row.end());
    return adoptVector(std::move(data), {static_cast<pybind11::ssize_t>(rows.size()),
                                         static_cast<pybind11::ssize_t>(columns)});
}

// Complex values (eigenvalues, Floquet multipliers) as a complex128 array (a copy).
inline pybind11::array_t<std::complex<double>> complexArray(
    const std::vector<std::complex<double>>& values) {
    pybind11::array_t<std::complex<double>> array(static_cast<pybind11::ssize_t>(values.size()));
    std::complex<double>* out = array.mutable_data();
    for (std::size_t k = 0; k < values.size(); ++k) out[k] = values[k];
    return array;
}

// An Eigen matrix (column major) as a C-order 2-D array (a copy).
inline pybind11::array_t<double> matrixFromEigen(const Eigen::MatrixXd& m) {
    std::vector<double> data;
    data.reserve(static_cast<std::size_t>(m.size()));
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        for (Eigen::Index c = 0; c < m.cols(); ++c) data.push_back(m(r, c));
    }
    return adoptVector(std::move(data), {static_cast<pybind11::ssize_t>(m.rows()),
                                         static_cast<pybind11::ssize_t>(m.cols())});
}

}  // namespace chainlab::python
