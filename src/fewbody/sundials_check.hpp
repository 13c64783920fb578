#pragma once
// One checking helper for every SUNDIALS return code (the SUNDIALS examples'
// check_flag): a negative flag, or a null pointer from a constructor, throws
// SundialsError naming the call, the flag and — for ARKODE calls — the
// flag's name (ARK_TOO_MUCH_WORK, ARK_ERR_FAILURE, ...).
#include <arkode/arkode_arkstep.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace impactdem {

class SundialsError : public std::runtime_error {
 public:
  SundialsError(std::string call, int flag, const std::string& what)
      : std::runtime_error(what), call_(std::move(call)), flag_(flag) {}
  const std::string& call() const { return call_; }
  int flag() const { return flag_; }

 private:
  std::string call_;
  int flag_;
};

// ARKODE flag name, e.g. "ARK_TOO_MUCH_WORK" (ERKStep and ARKStep share the
// table); the string comes from malloc and is freed here.
inline std::string arkode_flag_name(int flag) {
  char* name = ARKStepGetReturnFlagName(flag);
  std::string s = name != nullptr ? name : "unknown flag";
  std::free(name);
  return s;
}

// Throws when flag < 0. `detail` (optional) is appended, e.g. ARKODE's own
// error text captured by an error handler.
inline int sundials_check(int flag, std::string_view call, std::string_view detail = {}) {
  if (flag >= 0) return flag;
  std::string msg = std::string(call) + " failed with flag " + std::to_string(flag);
  if (call.starts_with("ERKStep") || call.starts_with("ARKStep"))
    msg += " (" + arkode_flag_name(flag) + ")";
  if (!detail.empty()) msg += ": " + std::string(detail);
  throw SundialsError(std::string(call), flag, msg);
}

// Constructors (SUNContext-created objects, ERKStepCreate, ...) return null on failure.
template <class T>
T* sundials_check_ptr(T* ptr, std::string_view call) {
  if (ptr == nullptr)
    throw SundialsError(std::string(call), 0, std::string(call) + " returned a null pointer");
  return ptr;
}

}  // namespace impactdem
