//! Wheel encoders and differential-drive odometry.

mod calibration;
mod diff_drive;
mod encoder;

pub use calibration::OdometryCalibration;
pub use diff_drive::DiffDriveOdometry;
pub use encoder::WheelEncoder;
