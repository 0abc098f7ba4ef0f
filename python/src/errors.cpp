// mapf.InputError: bad user input (a malformed file, a start on a blocked cell, ...) as the
// tool reports it, "FILE:LINE: what is wrong", with the file and the line as attributes.
// Other errors of the library map to Python's own: std::invalid_argument (an unknown solver,
// a bad parameter or value) to ValueError, std::out_of_range to IndexError.
#include <cstring>

#include <mapf/util/input_error.hpp>

#include "bindings.hpp"

namespace mapf::python {

namespace {

// The class object; it lives as long as the interpreter (one reference is never released,
// so no static destructor runs after Python has shut down).
PyObject* inputErrorClass = nullptr;

const char* kInputErrorDoc =
    "Bad input: a malformed file or a value that does not fit the problem.\n\n"
    "A subclass of ValueError. str(error) reads \"FILE:LINE: what is wrong\", as the mapf\n"
    "command prints it. Attributes:\n\n"
    "file\n    the file the error is in (str)\n"
    "line\n    its 1-based line, or 0 when the whole file is meant (int)\n";

void raiseInputError(const InputError& e) {
  py::object message = py::reinterpret_steal<py::object>(
      PyUnicode_DecodeUTF8(e.what(), static_cast<Py_ssize_t>(std::strlen(e.what())), "replace"));
  py::object error = py::reinterpret_steal<py::object>(
      message ? PyObject_CallFunctionObjArgs(inputErrorClass, message.ptr(), nullptr) : nullptr);
  if (!error) return;  // the failed call has set a Python error already
  py::object file = py::reinterpret_steal<py::object>(
      PyUnicode_DecodeFSDefaultAndSize(e.file().data(), static_cast<Py_ssize_t>(e.file().size())));
  if (!file || PyObject_SetAttrString(error.ptr(), "file", file.ptr()) != 0) return;
  py::object line = py::int_(e.line());
  if (PyObject_SetAttrString(error.ptr(), "line", line.ptr()) != 0) return;
  PyErr_SetObject(inputErrorClass, error.ptr());
}

}  // namespace

void bindErrors(py::module_& m) {
  py::dict defaults;  // for InputError objects made in Python
  defaults["file"] = py::none();
  defaults["line"] = 0;
  inputErrorClass = PyErr_NewExceptionWithDoc("mapf.InputError", kInputErrorDoc, PyExc_ValueError,
                                              defaults.ptr());
  if (!inputErrorClass) throw py::error_already_set();
  m.add_object("InputError", py::handle(inputErrorClass));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raiseInputError(e);
    }
  });
}

}  // namespace mapf::python
