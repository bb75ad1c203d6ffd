#include "convert.h"

#include "sensepath/core/error.h"

namespace sensepath::python {

using nlohmann::json;

json ToJson(py::handle value, const std::string& where) {
  if (value.is_none()) return nullptr;
  // bool before int: Python's bool is an int.
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    if (value.cast<py::int_>() < py::int_(0)) return value.cast<int64_t>();
    return value.cast<uint64_t>();
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    json out = json::object();
    for (const auto& [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k)) throw InputError(where + ": keys must be strings");
      const std::string key = k.cast<std::string>();
      out[key] = ToJson(v, where + "." + key);
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    json out = json::array();
    size_t i = 0;
    for (const auto& v : value) out.push_back(ToJson(v, where + "[" + std::to_string(i++) + "]"));
    return out;
  }
  // numpy scalars and arrays: their Python values (item() / tolist()).
  if (py::hasattr(value, "tolist")) return ToJson(value.attr("tolist")(), where);
  throw InputError(where + ": " + py::str(py::type::of(value).attr("__name__")).cast<std::string>() +
                   " is not a JSON value");
}

py::object FromJson(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return py::none();
    case json::value_t::boolean: return py::bool_(j.get<bool>());
    case json::value_t::number_integer: return py::int_(j.get<int64_t>());
    case json::value_t::number_unsigned: return py::int_(j.get<uint64_t>());
    case json::value_t::number_float: return py::float_(j.get<double>());
    case json::value_t::string: return py::str(j.get_ref<const std::string&>());
    case json::value_t::array: {
      py::list out;
      for (const json& v : j) out.append(FromJson(v));
      return out;
    }
    case json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : j.items()) out[py::str(k)] = FromJson(v);
      return out;
    }
    default: return py::none();  // binary and discarded values never come out of the library
  }
}

namespace {
std::string OptionText(py::handle handle, const std::string& key) {
  const auto value = py::reinterpret_borrow<py::object>(handle);
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  // An int's digits, and for a float the shortest text that reads back to the same value
  // (repr of the Python value, so numpy scalars give the same text as the numbers they hold).
  if (py::isinstance<py::int_>(value) || py::hasattr(value, "__index__"))
    return py::repr(py::int_(value)).cast<std::string>();
  if (py::isinstance<py::float_>(value) || py::hasattr(value, "__float__"))
    return py::repr(py::float_(value)).cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string out;
    for (const auto& v : value) out += (out.empty() ? "" : ",") + OptionText(v, key);
    return out;
  }
  throw InputError("option " + key + ": " +
                   py::str(py::type::of(value).attr("__name__")).cast<std::string>() +
                   " is not a number, bool, string or list");
}
}  // namespace

KeyValues ToKeyValues(const py::dict& options) {
  KeyValues kv;
  for (const auto& [k, v] : options) {
    const std::string key = k.cast<std::string>();
    kv[key] = OptionText(v, key);
  }
  return kv;
}

py::array_t<double> ToArray(std::vector<double> values) {
  auto* owned = new std::vector<double>(std::move(values));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>({static_cast<py::ssize_t>(owned->size())}, owned->data(), free);
}

}  // namespace sensepath::python
