#include "json_bridge.hpp"

#include <cstdint>

namespace py = pybind11;
using nlohmann::json;

namespace chainlab::python {

py::object toPython(const json& value) {
    switch (value.type()) {
        case json::value_t::boolean:
            return py::bool_(value.get<bool>());
        case json::value_t::number_integer:
            return py::int_(value.get<std::int64_t>());
        case json::value_t::number_unsigned:
            return py::int_(value.get<std::uint64_t>());
        case json::value_t::number_float:
            return py::float_(value.get<double>());
        case json::value_t::string:
            return py::str(value.get_ref<const std::string&>());
        case json::value_t::array: {
            py::list list;
            for (const json& element : value) list.append(toPython(element));
            return std::move(list);
        }
        case json::value_t::object: {
            py::dict dict;
            for (const auto& item : value.items())
                dict[py::str(item.key())] = toPython(item.value());
            return std::move(dict);
        }
        default:  // null, and the binary and discarded values no core document holds
            return py::none();
    }
}

std::optional<Problem> fromPython(py::handle value, const std::string& field, json& out) {
    // bool before int: Python's bool is an int.
    if (value.is_none()) {
        out = nullptr;
    } else if (py::isinstance<py::bool_>(value)) {
        out = value.cast<bool>();
    } else if (py::hasattr(value, "tolist") && py::hasattr(value, "dtype")) {
        // NumPy arrays and scalars, before the integer test: an array has __index__ too.
        return fromPython(value.attr("tolist")(), field, out);
    } else if (py::isinstance<py::int_>(value) ||
               (!py::isinstance<py::float_>(value) && PyIndex_Check(value.ptr()))) {
        const py::int_ integer = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
        const long long v = PyLong_AsLongLong(integer.ptr());
        if (v == -1 && PyErr_Occurred()) {
            PyErr_Clear();
            return Problem{field, "is too large (is " + py::str(value).cast<std::string>() + ")"};
        }
        out = v;
    } else if (py::isinstance<py::float_>(value)) {
        out = value.cast<double>();
    } else if (py::isinstance<py::str>(value)) {
        out = value.cast<std::string>();
    } else if (py::isinstance<py::dict>(value)) {
        out = json::object();
        for (const auto item : value.cast<py::dict>()) {
            if (!py::isinstance<py::str>(item.first)) {
                return Problem{field, "has a key that is not a string"};
            }
            const std::string key = item.first.cast<std::string>();
            json element;
            if (auto problem =
                    fromPython(item.second, field.empty() ? key : field + "." + key, element)) {
                return problem;
            }
            out[key] = std::move(element);
        }
    } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
        out = json::array();
        std::size_t index = 0;
        for (const py::handle element : value) {
            json converted;
            if (auto problem =
                    fromPython(element, field + "[" + std::to_string(index++) + "]", converted)) {
                return problem;
            }
            out.push_back(std::move(converted));
        }
    } else {
        return Problem{
            field, "cannot be given as a Python " +
                       py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>()};
    }
    return std::nullopt;
}

}  // namespace chainlab::python
