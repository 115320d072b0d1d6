// Fixture: the rule check must reject exactly the lines 4, 5, 7, 8, 9, 10 and 11 below, in this
// order (test safety_forbidden_constructs_selftest matches each diagnostic); comment lines such
// as line 6 and harmless identifiers (line 12) must not be reported.
#include <vector>
inline int bad_vector() { std::vector<int> v; v.push_back(1); return v[0]; }
// inline void commented_out() { throw 1; }
inline int* bad_new() { return new int(1); }
inline void* bad_malloc() { return malloc(4); }
inline void bad_throw() { throw 1; }
inline void bad_loop() { while (true) { } }
inline int bad_rtti(const Base* b) { return dynamic_cast<const Derived*>(b) != nullptr; }
inline int renewed(int freedom) { return freedom; }
