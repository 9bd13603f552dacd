#include "value_class.hpp"

#include <cstdlib>
#include <cstring>
#include <new>

namespace hexapod::bindings {

namespace {

constexpr py::ssize_t kMaxArrayValuesInRepr = 36;  // a 6x6 Jacobian still shows in full

bool is_enum_member(const py::handle& value) {
  static const py::object enum_type = py::module_::import("enum").attr("Enum");  // lives as long as the module
  return py::isinstance(value, enum_type);
}

/// A default that inspect's text-signature parser accepts: None, bool, int, finite float, str, and
/// tuples of them (it refuses names that are not constants and any call, so nan and enums cannot be written).
bool is_literal(const py::handle& value) {
  PyObject* p = value.ptr();
  if (value.is_none() || PyBool_Check(p) || PyLong_CheckExact(p) || PyUnicode_CheckExact(p)) return true;
  if (PyFloat_CheckExact(p)) return std::isfinite(PyFloat_AS_DOUBLE(p));
  if (PyTuple_CheckExact(p)) {
    for (const auto item : py::reinterpret_borrow<py::tuple>(value))
      if (!is_literal(item)) return false;
    return true;
  }
  return false;
}

/// "name(self, a, b=1.0, *, c=...)" from pybind11's record, or "" when the record cannot say it
/// (overloads, *args/**kwargs). Arguments bound without py::arg are positional-only "argN", as
/// pybind11 names them.
std::string text_signature(const py::detail::function_record& rec) {
  if (rec.next != nullptr || rec.nargs_pos_only > (rec.is_method ? 1 : 0) || rec.has_args || rec.has_kwargs) return "";
  const std::size_t named = rec.args.size() - (rec.is_method && !rec.args.empty() ? 1 : 0);
  const std::size_t total = rec.nargs - (rec.is_method ? 1 : 0);
  if (named != 0 && named != total) return "";
  std::string signature = std::string(rec.name) + "(";
  const char* separator = "";
  if (rec.is_method) signature += "self", separator = ", ";
  for (std::size_t k = 0; k < total; ++k) {
    const std::size_t i = k + (rec.is_method ? 1 : 0);  // index in rec.args
    signature += separator, separator = ", ";
    if (named == 0) {
      signature += "arg" + std::to_string(k);
      continue;
    }
    if (i == rec.nargs_pos) signature += "*, ";  // py::kw_only() before this argument
    const auto& arg = rec.args[i];
    if (arg.name == nullptr || arg.name[0] == '\0') return "";
    signature += arg.name;
    if (arg.value) signature += "=" + (is_literal(arg.value) ? std::string(py::repr(arg.value)) : std::string("..."));
  }
  if (named == 0 && total > 0) signature += ", /";
  return signature + ")";
}

void set_text_signature(const py::handle& function) {
  if (!PyCFunction_Check(function.ptr())) return;
  PyObject* self = PyCFunction_GET_SELF(function.ptr());
  const py::detail::function_record* rec = self ? py::detail::function_record_ptr_from_PyObject(self) : nullptr;
  if (rec == nullptr) return;  // not a pybind11 function
  PyMethodDef* def = reinterpret_cast<PyCFunctionObject*>(function.ptr())->m_ml;
  const char* doc = def->ml_doc != nullptr ? def->ml_doc : "";
  if (std::strstr(doc, ")\n--\n\n") != nullptr) return;  // done already
  const std::string signature = text_signature(*rec);
  if (signature.empty()) return;
  // pybind11 allocated ml_doc with strdup and frees it with std::free: replace it the same way.
  char* replaced = strdup((signature + "\n--\n\n" + doc).c_str());
  if (replaced == nullptr) throw std::bad_alloc();
  std::free(const_cast<char*>(def->ml_doc));
  def->ml_doc = replaced;
}

void set_text_signatures_of_class(const py::handle& cls) {
  const py::dict members(cls.attr("__dict__"));  // a copy: the class __dict__ is a mappingproxy
  for (const auto item : members) {
    py::handle value = item.second;
    if (PyInstanceMethod_Check(value.ptr())) value = PyInstanceMethod_GET_FUNCTION(value.ptr());
    if (py::isinstance(value, py::module_::import("builtins").attr("staticmethod"))) {
      set_text_signature(value.attr("__func__"));
      continue;
    }
    set_text_signature(value);
  }
}

}  // namespace

std::string repr_value(const py::handle& value) {
  if (PyFloat_Check(value.ptr())) return py::repr(py::float_(py::reinterpret_borrow<py::object>(value)));
  if (is_enum_member(value))
    return std::string(py::str(py::type::handle_of(value).attr("__name__"))) + "." + std::string(py::str(value.attr("name")));
  if (py::isinstance<py::array>(value)) {
    const auto array = py::reinterpret_borrow<py::array>(value);
    if (array.size() > kMaxArrayValuesInRepr) {
      std::string shape;
      for (py::ssize_t i = 0; i < array.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(array.shape(i));
      return "array(shape=(" + shape + (array.ndim() == 1 ? ",)" : ")") + ")";
    }
    return py::repr(array.attr("tolist")());
  }
  if (PyList_Check(value.ptr()) || PyTuple_Check(value.ptr())) {
    const bool list = PyList_Check(value.ptr());
    std::string out = list ? "[" : "(";
    const auto items = py::reinterpret_borrow<py::sequence>(value);
    for (py::ssize_t i = 0; i < static_cast<py::ssize_t>(items.size()); ++i)
      out += (i ? ", " : "") + repr_value(items[i]);
    return out + (list ? "]" : (items.size() == 1 ? ",)" : ")"));
  }
  return py::repr(value);
}

std::string repr_attributes(const py::handle& self, const std::vector<std::string>& names) {
  std::string out = std::string(py::str(py::type::handle_of(self).attr("__name__"))) + "(";
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i ? ", " : "") + names[i] + "=" + repr_value(self.attr(names[i].c_str()));
  return out + ")";
}

void add_text_signatures(py::module_& module) {
  const py::dict members = py::reinterpret_borrow<py::dict>(module.attr("__dict__"));
  for (const auto item : members) {
    const py::handle value = item.second;
    if (PyType_Check(value.ptr())) set_text_signatures_of_class(value);
    else set_text_signature(value);
  }
}

}  // namespace hexapod::bindings
