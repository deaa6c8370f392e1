#pragma once
// The name of each constraint, as the JSON, the CSVs and the report spell it: one spelling, which
// the modules stamp on their results and the registry (registry.cpp) lists them by.

#include <string_view>

namespace syncopt::constraints::names {

inline constexpr std::string_view kConeLock = "cone_lock";
inline constexpr std::string_view kBlocking = "blocking";
inline constexpr std::string_view kSyncCapacity = "sync_capacity";
inline constexpr std::string_view kBlockOut = "block_out";
inline constexpr std::string_view kIndexing = "indexing";
inline constexpr std::string_view kGeometry = "geometry";
inline constexpr std::string_view kThermal = "thermal";
inline constexpr std::string_view kPackage = "package";
inline constexpr std::string_view kConePressure = "cone_pressure";
inline constexpr std::string_view kConeLockEndOfLife = "cone_lock_end_of_life";
inline constexpr std::string_view kBlockingEndOfLife = "blocking_end_of_life";
inline constexpr std::string_view kWearReserve = "wear_reserve";
inline constexpr std::string_view kCoating = "coating";
inline constexpr std::string_view kRingTemperature = "ring_temperature";

} // namespace syncopt::constraints::names
