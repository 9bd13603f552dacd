#pragma once
// The Python habits of a bound C++ value type, in one place so that every bind_*.cpp gets them the
// same way:
//   def_repr(cls, {"a", "b"})    __repr__ "Type(a=..., b=...)" from the Python attributes (floats as
//                                repr(float): 1.4e-14, never %f; enum members as Type.MEMBER)
//   def_copy(cls)                __copy__ / __deepcopy__ through the C++ copy constructor
//   def_options(cls, validate, field("name", &T::name, "doc"), ...)
//                                a whole options struct: keyword-only constructor (defaults from T{},
//                                unknown keyword -> TypeError), read-write fields, __eq__, __repr__,
//                                copy and pickle (state = a dict of the fields)
//   def_result(cls, field("name", &T::name, "doc"), ...)
//                                a result struct of plain fields: read-only fields, copy, repr and
//                                pickle (state = a dict of the fields)
// Models and results with converted fields (poses, anchors) write their py::pickle by hand (state =
// a dict of what the constructor takes, or of the fields) and use def_repr / def_copy.
#include <pybind11/pybind11.h>

#include <cmath>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace hexapod::bindings {

namespace py = pybind11;

/// A value as shown inside a repr: float -> repr(float); enum member -> Type.MEMBER; numpy array ->
/// nested list on one line (more than 36 values: "array(shape=(...))"); anything else -> repr().
std::string repr_value(const py::handle& value);

/// "Type(a=..., b=...)": the object's type name and the attributes `names` through repr_value.
std::string repr_attributes(const py::handle& self, const std::vector<std::string>& names);

template <class Class>
void def_repr(Class& cls, std::vector<std::string> names) {
  cls.def("__repr__", [names](const py::object& self) { return repr_attributes(self, names); });
}

template <class T, class... Extra>
void def_copy(py::class_<T, Extra...>& cls) {
  cls.def("__copy__", [](const T& self) { return T(self); });
  cls.def("__deepcopy__", [](const T& self, const py::dict&) { return T(self); }, py::arg("memo"));
}

/// __eq__ from `equal(const T&, const T&)`; another type gives NotImplemented (so == is False, as
/// Python does), and the signature takes `object` as object.__eq__ does.
template <class T, class Equal>
void def_eq(py::class_<T>& cls, Equal equal) {
  cls.def("__eq__", [equal](const T& self, const py::object& other) -> py::object {
    if (!py::isinstance<T>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
    return py::bool_(equal(self, other.cast<const T&>()));
  }, py::arg("other"));
}

/// One field of an options struct.
template <class T, class M>
struct Field {
  const char* name;
  M T::*member;
  const char* doc;
};
template <class T, class M>
Field<T, M> field(const char* name, M T::*member, const char* doc = "") {
  return {name, member, doc};
}

/// True for Eigen dense types (they have .array()).
template <class M, class = void>
struct has_array : std::false_type {};
template <class M>
struct has_array<M, std::void_t<decltype(std::declval<const M&>().array())>> : std::true_type {};

/// Field equality for __eq__: NaN equals NaN (a NaN option means "off", e.g. max_measurement_step).
template <class M>
bool same_field_value(const M& a, const M& b) {
  if constexpr (std::is_floating_point_v<M>) return a == b || (std::isnan(a) && std::isnan(b));
  else if constexpr (has_array<M>::value)
    return ((a.array() == b.array()) || (a.array().isNaN() && b.array().isNaN())).all();  // Eigen
  else return a == b;  // numbers, enums, std::vector<std::string>, ...
}

/// A field's value as a Python object (a py::object field as it is).
template <class M>
py::object field_object(const M& value) {
  if constexpr (std::is_base_of_v<py::handle, M>) return py::reinterpret_borrow<py::object>(value);
  else return py::cast(value);
}

/// py::pickle for a struct whose fields are plain values: state = a dict of the fields. Restores
/// exactly what was pickled; keys missing from an older pickle keep their defaults (T{}), unknown
/// keys raise ValueError.
template <class T, class... M>
auto fields_pickle(Field<T, M>... fields) {
  return py::pickle(
      [fields...](const T& value) {
        py::dict state;
        ((state[fields.name] = field_object(value.*(fields.member))), ...);
        return state;
      },
      [fields...](const py::dict& state) {
        T value{};
        std::size_t known = 0;
        auto restore = [&](const auto& f) {
          if (!state.contains(f.name)) return;
          using Member = std::remove_reference_t<decltype(value.*(f.member))>;
          value.*(f.member) = state[f.name].template cast<Member>();
          ++known;
        };
        (restore(fields), ...);
        if (known != state.size())
          throw py::value_error(std::string(py::str(py::type::handle_of<T>().attr("__name__"))) +
                                " pickle: unknown field in " + std::string(py::repr(state)));
        return value;
      });
}

/// Binds a result struct T whose fields are all plain values: read-only fields, pickle (state = a
/// dict of the fields, as fields_pickle), copy and repr.
template <class T, class... Extra, class... M>
void def_result(py::class_<T, Extra...>& cls, Field<T, M>... fields) {
  (cls.def_readonly(fields.name, fields.member, fields.doc), ...);
  cls.def(fields_pickle(fields...));
  def_copy(cls);
  def_repr(cls, {fields.name...});
}

/// Binds an options struct T whose fields are all plain values (numbers, bools, enums, Eigen
/// vectors with pybind11/eigen.h included). `validate(const T&)` runs after keyword construction
/// (throw std::invalid_argument -> HexapodError); attribute assignment is not validated (the C++
/// call that takes the options checks them, as in C++). __setstate__ restores exactly what was
/// pickled; keys missing from an older pickle keep their defaults, unknown keys raise ValueError.
template <class T, class Validate, class... M>
void def_options(py::class_<T>& cls, Validate validate, Field<T, M>... fields) {
  const T defaults{};
  cls.def(py::init([validate, fields...](const M&... values) {
            T options{};
            ((options.*(fields.member) = values), ...);
            validate(options);
            return options;
          }),
          py::kw_only(),
          py::arg_v(fields.name, defaults.*(fields.member), repr_value(py::cast(defaults.*(fields.member))).c_str())...);
  (cls.def_readwrite(fields.name, fields.member, fields.doc), ...);
  def_eq(cls, [fields...](const T& a, const T& b) {
    return (same_field_value(a.*(fields.member), b.*(fields.member)) && ...);
  });
  cls.def(fields_pickle(fields...));
  def_copy(cls);
  def_repr(cls, {fields.name...});
}

/// Sets `name` on a finished py::native_enum (or any Python class) to a method: `f(member)`.
template <class F>
void set_enum_method(const py::object& enum_class, const char* name, F f) {
  py::cpp_function method(std::move(f), py::name(name), py::is_method(enum_class));  // an instancemethod already
  enum_class.attr(name) = method;
}
/// Sets `name` on a finished py::native_enum to a read-only property `f(member)`.
template <class F>
void set_enum_property(const py::object& enum_class, const char* name, F f, const char* doc) {
  py::cpp_function getter(std::move(f));
  enum_class.attr(name) = py::module_::import("builtins").attr("property")(getter, py::none(), py::none(), doc);
}

/// Gives every function and method of `module` (and of its classes) a __text_signature__ so that
/// inspect.signature() works: CPython reads it from a first docstring line "name(args)\n--\n\n".
/// pybind11's typed signature stays the first line of __doc__ (pybind11-stubgen reads it). Call it
/// last in PYBIND11_MODULE. Overloaded functions keep no text signature (no single one is true).
void add_text_signatures(py::module_& module);

}  // namespace hexapod::bindings
