// Python bindings of pose.hpp's rotation projection: nearest_rotation (SVD projection onto SO(3))
// and rotation_defect, for one (3,3) matrix or a batch (N,3,3). Rotations read from files (a CSV
// with 5 decimals) miss the 1e-6 rigidity check of every pose argument; these make them rotations.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "convert.hpp"
#include "hexapod/pose.hpp"

namespace hexapod::bindings {

namespace {

using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

/// The matrices of a (3,3) or (N,3,3) argument; `single` tells which.
Array matrices(const py::handle& object, bool& single) {
  const Array a = as_array(object, "matrix");
  single = a.ndim() == 2 && a.shape(0) == 3 && a.shape(1) == 3;
  if (!single && !(a.ndim() == 3 && a.shape(1) == 3 && a.shape(2) == 3))
    throw InvalidArgument("matrix: expected shape (3, 3) or (N, 3, 3); got " + shape_string(a));
  const py::ssize_t n = single ? 1 : a.shape(0);
  for (py::ssize_t k = 0; k < n; ++k)
    if (!Eigen::Map<const RowMajor3>(a.data() + 9 * k).allFinite())
      throw InvalidArgument(single ? std::string("matrix: must be finite")
                                   : "matrix[" + std::to_string(k) + "]: must be finite");
  return a;
}

}  // namespace

void bind_rotation_projection(py::module_& m) {
  m.def("nearest_rotation", [](const py::handle& object) {
        bool single = false;
        const Array a = matrices(object, single);
        const py::ssize_t n = single ? 1 : a.shape(0);
        py::array_t<double> out = single ? py::array_t<double>({3, 3}) : py::array_t<double>({n, py::ssize_t(3), py::ssize_t(3)});
        const double* in = a.data();
        double* data = out.mutable_data();
        {
          py::gil_scoped_release release;
          for (py::ssize_t k = 0; k < n; ++k)
            Eigen::Map<RowMajor3>(data + 9 * k) = nearest_rotation(Eigen::Map<const RowMajor3>(in + 9 * k));
        }
        return out;
      }, py::arg("matrix"),
      "The rotation nearest to a 3x3 matrix (Frobenius norm; SVD projection onto SO(3)), or to each of\n"
      "an (N,3,3) batch. For rotations read from files with few decimals; check rotation_defect first\n"
      "when the input may be far from a rotation.");
  m.def("rotation_defect", [](const py::handle& object) -> py::object {
        bool single = false;
        const Array a = matrices(object, single);
        if (single) return py::float_(rotation_defect(Eigen::Map<const RowMajor3>(a.data())));
        const py::ssize_t n = a.shape(0);
        py::array_t<double> out(n);
        for (py::ssize_t k = 0; k < n; ++k) out.mutable_data()[k] = rotation_defect(Eigen::Map<const RowMajor3>(a.data() + 9 * k));
        return std::move(out);
      }, py::arg("matrix"),
      "max |R^T R - I| + |det R - 1| of a 3x3 matrix (a float), or of each of an (N,3,3) batch (an array).\n"
      "Pose arguments must have a defect of at most 1e-6.");
}

}  // namespace hexapod::bindings
