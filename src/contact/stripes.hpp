#pragma once
// A parallel Gauss-Seidel schedule that gives the same answer for any number
// of threads. The cell is cut into S horizontal stripes at least one contact
// length high, and every grain belongs to the stripe of its centre at the
// list rebuild. A contact between two grains of stripe k belongs to class k;
// one between stripes k and k+1 (cyclically, across the Lees-Edwards
// boundary too) to the boundary class of k. Interior classes share no grain,
// nor do even boundaries, nor odd ones: three phases per sweep, each of
// independent classes, each class swept in its own fixed order. S depends
// only on the cell and the cutoff, never on the thread count.
#include "contact/contact_set.hpp"
#include "core/grains.hpp"

namespace cdrheo {

// Reorders the contacts by class (stable: key order inside a class) and fills
// the schedule. Fewer than 4 stripes fit: left serial (empty schedule).
// Returns the number of stripes used (0 when serial).
int schedule_by_stripes(ContactSet& c, const Grains& g, double L, double cutoff, int max_stripes = 16);

}  // namespace cdrheo
