#pragma once
// What becomes of an exception nothing else caught: the programs' mains and every background
// job's thread end it here, as the one-line error every other failure gives, instead of letting
// std::terminate abort the process. (Bad input is reported as values; an exception that gets
// this far is a bug or the machine running out of memory.)

#include <cstdio>
#include <functional>
#include <string>

namespace ks {

/// What the exception being handled says: its what() for a std::exception, "out of memory" for
/// std::bad_alloc, and "an unknown exception" for anything else thrown. Call it in a catch block.
std::string escaped_exception_message();

/// Runs a program's main body and returns its exit code; an exception escaping it is printed as
/// "PROGRAM: stopped by an unexpected error: WHAT" on `err` and ends in exit code 1.
int run_catching_escapes(const char* program, const std::function<int()>& body,
                         std::FILE* err = stderr);

}  // namespace ks
