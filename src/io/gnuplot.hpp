#pragma once
// Running gnuplot on the figure scripts.
//
// Script convention: run_gnuplot defines two gnuplot string variables before
// the script runs,
//   datadir  directory holding the tables the script plots (see io/table.hpp)
//   outstem  output path without extension;
// the script reads its tables from datadir and writes outstem.'.png'
// (set terminal pngcairo) and outstem.'.pdf' (set terminal pdfcairo).
#include <string>

namespace cdrheo::io {

// Full path of the first executable "gnuplot" in PATH; throws cdrheo::Error
// if there is none.
std::string find_gnuplot();

// Runs `gnuplot -e "datadir='<data_dir>'; outstem='<out_stem>'" <script>`
// directly (no shell, so spaces and quotes in paths are safe) and waits.
// Throws cdrheo::Error if the script is missing or gnuplot fails.
void run_gnuplot(const std::string& script, const std::string& data_dir,
                 const std::string& out_stem);

}  // namespace cdrheo::io
