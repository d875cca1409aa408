#pragma once
// The replicas behind a sweep's points in a figure's HDF5 and table header
// (store/replicas.hpp, measure/replica_mean.hpp): what each replica gave and
// how the point's value and error were combined from them. Written only for
// points run as two or more replicas; a point run once is its run.
#include <string>
#include <vector>

#include "io/h5file.hpp"
#include "measure/replica_mean.hpp"

namespace cdrheo::app {

// One line for a table header: how many replicas each point has and how
// they were combined.
std::string replica_rule_text(std::size_t replicas);

// Under `group`, for the points in order (nullptr: a point that did not run,
// written as NaN and seed -1), each with R replicas:
//   @count R, @combination (replica_rule_text),
//   seed, <q>, <q>_err [points x R]: each replica's seed, value and within-run error,
//   <q>_scatter_err, <q>_within_err [points]: the error from the replicas'
//     scatter alone and from their own errors alone (the value drawn is
//     the larger of the two),
//   @verdict_<i> (i = point * R + replica): its flow status or "trusted" /
//     why its solves are not trusted.
// A replica without a value of q (a flow that is not steady) has NaN there.
void write_replicas_h5(io::H5Writer& h5, const std::string& group,
                       const std::vector<const std::vector<measure::ReplicaValues>*>& points,
                       const std::vector<std::string>& quantities);

}  // namespace cdrheo::app
