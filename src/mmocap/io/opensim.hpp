#pragma once
// OpenSim exports (docs/REPORTS.md, "OpenSim export"): the sensors' orientations as OpenSense's orientation file
// (.sto), for OpenSim's IMU placer and IMU inverse kinematics, and the root's translation as a motion file (.mot).
//
// The .sto is OpenSim's STO table of DataType=Quaternion (OpenSim/Common/STOFileAdapter.h, DelimFileAdapter.h):
//   DataRate=100.000000
//   DataType=Quaternion
//   version=3
//   OpenSimVersion=4.5
//   endheader
//   time<TAB>pelvis_imu<TAB>femur_r_imu<TAB>...
//   0.01<TAB>w,x,y,z<TAB>w,x,y,z ...
// columns separated by a tab, the four components of a quaternion (scalar first, as SimTK::Quaternion) by
// commas. The IMUs are named as OpenSense's examples and the Rajagopal/gait models name the bodies they sit on:
// pelvis_imu, femur_r_imu, tibia_r_imu, calcn_r_imu and the left twins (_l).
//
// Frames. OpenSim's ground G is Y up: G_x = W_x (forward at the start), G_y = W_z (up), G_z = -W_y (right). Each
// IMU's orientation is q_GS = q_GW q_WB q_BS (the estimate's segment orientation q_WB and the body file's
// mounting q_BS): the sensor's own axes, as a real IMU reports them, so the IMU placer finds each sensor's
// place on the model from the first frame (sensor_to_opensim_rotations 0 0 0: the file is already Y up).
//
// The .mot (OpenSim's Storage text with a name line, version=1, nRows, nColumns, inDegrees, endheader) holds
// time and pelvis_tx, pelvis_ty, pelvis_tz in metres, in G: the root raised by the standing height, as the BVH
// export does, so that the soles stand on the floor y = 0 at the start.
//
// A NaN orientation or position holds the last finite one (the first finite before any), so that OpenSim's
// solver never reads a NaN; the reader gives back what the file says.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "mmocap/core/body.hpp"
#include "mmocap/core/segment.hpp"
#include "mmocap/core/trajectory.hpp"

namespace mmocap {

// OpenSense's name of the IMU on each segment ("pelvis_imu", "femur_l_imu", "tibia_l_imu", "calcn_l_imu", ...).
std::string opensense_imu_name(Segment s);

// q_GW: OpenSim's ground G (Y up, Z right) from W (Z up, Y left).
Eigen::Quaterniond q_opensim_ground_from_w();

struct OpenSimExportOptions {
  std::string opensim_version = "4.5";  // written as OpenSimVersion= (OpenSim ignores it when reading)
};

// The .sto text. Throws InputError naming `source` when the trajectory has no orientations for all seven
// segments, the body a mounting, or there are no samples.
std::string make_opensense_orientations(const Trajectory& traj, const Body& body, const std::string& source,
                                        const OpenSimExportOptions& options = {});
// The .mot text of the root's translation. `name` is the file's first line.
std::string make_opensim_root_motion(const Trajectory& traj, const Body& body, const std::string& name);

// What an OpenSense orientation file holds, as read back.
struct OpenSenseOrientations {
  double data_rate_hz = 0;                       // the DataRate key
  std::vector<std::string> imu_names;            // column labels after time
  std::vector<double> time_s;
  std::vector<std::vector<Eigen::Quaterniond>> q_GS;  // [column][row]
};
// Reads a .sto with DataType=Quaternion. Throws InputError naming the file, the line and what was expected
// (no endheader, another DataType, a first column other than time, a row of the wrong length, a quaternion
// without four components, a field that is not a number).
OpenSenseOrientations read_opensense_orientations(const std::string& path);

// An OpenSim .mot/.sto table of numbers: the labels after time, and the rows.
struct OpenSimTable {
  std::vector<std::string> labels;
  std::vector<double> time_s;
  std::vector<std::vector<double>> columns;  // [column][row]
  bool in_degrees = false;
};
OpenSimTable read_opensim_motion(const std::string& path);

}  // namespace mmocap
