// Fixture: the rule check must reject this file (test safety_forbidden_constructs_selftest).
#include <vector>
inline int bad() { std::vector<int> v; v.push_back(1); return v[0]; }
