#pragma once
// A parallel Gauss-Seidel schedule that gives the same answer for any number
// of threads. The cell is cut into S horizontal stripes (S even) at least one
// contact length high, and every grain belongs to the stripe of its centre at
// the list rebuild. Class k holds the contacts inside stripe k and those
// between stripes k and k+1 (cyclically, across the Lees-Edwards boundary
// too), so it touches the grains of stripes k and k+1 only: the even classes
// share no grain, nor do the odd ones. Two phases per sweep (even classes,
// then odd), each class swept in its own fixed order. S depends only on the
// cell and the cutoff, never on the thread count.
#include "contact/contact_set.hpp"
#include "core/grains.hpp"

namespace cdrheo {

// Stripes that fit: even, at most max_stripes, each at least `cutoff` high;
// 0 when fewer than 4 fit (the solver then runs serially).
int stripe_count(double L, double cutoff, int max_stripes = 16);

// Reorders the contacts by class (stable: the incoming order inside a class)
// and fills the schedule; with fewer than 4 stripes the schedule is left
// empty (serial). Returns the number of stripes used (0 when serial).
int schedule_by_stripes(ContactSet& c, const Grains& g, double L, double cutoff, int max_stripes = 16);

}  // namespace cdrheo
