#pragma once
// numpy is needed only for arrays (frames, images, a record's per-step values); the rest
// of the module (scenarios, runs, run.json) works without it. What needs it asks first,
// so a missing numpy is one ImportError saying what needed it and how to install it,
// not pybind11's failure deep inside an array's construction.
namespace dvp::python {

// Raises ImportError ("dvpsim.render needs numpy, which is not installed: ...") unless
// numpy imports; `what` names the function or attribute.
void require_numpy(const char* what);

}  // namespace dvp::python
