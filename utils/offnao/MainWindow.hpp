// Off-Nao's window (§3.2.2): the tabs of the 2010 tool over one RobotState, fed by a robot's
// stream (QTcpSocket, the protocol of robot/transmitter/OffNaoProtocol.hpp) or a recording
// (RecordingModel, stepped with a slider). Remote control (§3.4.3) works from every tab.
#pragma once

#include <QMainWindow>
#include <QString>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "Calibration.hpp"
#include "CameraTuning.hpp"
#include "Overlay.hpp"
#include "PlotBuffer.hpp"
#include "RemoteControl.hpp"
#include "Stream.hpp"

class QTcpSocket;
class QTabWidget;
class QSlider;
class QLabel;
class QTableWidget;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QLineEdit;
class QTimer;

namespace offnao::tool {

class ImageWidget;
class FieldWidget;
class PlotWidget;
class CloudWidget;

struct WindowOptions {
  std::string colourTable;   // for re-running vision and as the calibration's start
  std::string secret;        // offnao.secret of the robot, for commands
  double rateHz = 30;        // what the stream is asked for
  std::string offsetsFile = "offnao-camera-offsets.cfg";  // where the kinematic calibration is saved
};

class MainWindow : public QMainWindow {
 public:
  explicit MainWindow(WindowOptions options);
  ~MainWindow() override;

  // Throws recording::RecordingError naming the file.
  void openRecording(const std::string& path);
  void connectTo(const QString& host, quint16 port);
  void showFrame(std::size_t index);  // a recording's frame

  // The scripted mode (main.cpp --screenshot-dir): each tab's picture, and the image and field
  // at their own sizes. Returns the files written.
  std::vector<std::string> screenshots(const std::string& dir, const std::vector<std::string>& tabs);
  static const std::vector<std::string>& tabNames();

  // The keys held for remote control (§3.4.3), as if typed: the scripted mode's --keys.
  void pressKeys(const std::string& keys) {
    for (char k : keys) remote_.keyDown(static_cast<unsigned char>(k));
  }
  // The scripted mode's --autotune: the controls named in `start` set to their values and sent to
  // the robot (all of them), then Auto Tune from there, as the Camera tab's button. Throws
  // std::invalid_argument on a name that is no control or a value outside its range.
  void startAutoTune(const std::vector<std::pair<std::string, int>>& start);
  struct AutoTuneSummary {
    bool started = false, done = false;
    int trials = 0;
    double startEntropy = -1, bestEntropy = -1;  // bits: the first frame measured, the best
    std::vector<CameraControl> best;
  };
  const AutoTuneSummary& autoTune() const { return tune_; }
  const StreamCounts& counts() const { return counts_; }
  const RobotState& state() const { return state_; }
  bool connected() const;
  std::string lastError() const { return lastError_; }

 protected:
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;

 private:
  QWidget* makeOverview();
  QWidget* makeVision();
  QWidget* makeCalibration();
  QWidget* makeGraph();
  QWidget* makeKinematics();
  QWidget* makeCamera();
  void refresh();           // every tab from state_
  void refreshVision();
  void refreshCalibration();
  void refreshKinematics();
  void refreshCamera();
  void fillDataList();
  void readSocket();
  void send(const std::vector<std::uint8_t>& message);
  void sendCommand(const std::string& command, const recording::json& args);
  void autoTuneStep();
  void saveOffsets();

  WindowOptions options_;
  RobotState state_;
  StreamCounts counts_;
  std::unique_ptr<RecordingModel> recording_;
  std::size_t frameIndex_ = 0;
  QTcpSocket* socket_ = nullptr;
  StreamSplitter splitter_;
  std::vector<PlotGroup> plots_;
  std::int64_t lastPlottedUs_ = -1;
  RemoteControl remote_;
  QTimer* remoteTimer_ = nullptr;
  std::shared_ptr<const vision::ColourTable> table_;
  std::unique_ptr<VisionRerun> rerun_;
  ColourTraining training_;
  std::unique_ptr<vision::ColourTable> trained_;
  float cloudYaw_ = 0.6f, cloudPitch_ = 0.4f;
  std::unique_ptr<HillClimb> climb_;
  AutoTuneSummary tune_;
  std::int64_t climbFrameUs_ = 0;
  int climbSettle_ = 0;  // new frames still to skip before measuring the settings sent last
  std::uint64_t commandsSent_ = 0;  // commands sent on this connection: counts_.commandReplies catches up
  std::string lastError_;

  QTabWidget* tabs_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* status_ = nullptr;
  // Overview
  ImageWidget* overviewImage_ = nullptr;
  FieldWidget* field_ = nullptr;
  QTableWidget* data_ = nullptr;
  // Vision
  ImageWidget* visionImage_ = nullptr;
  std::vector<std::pair<QCheckBox*, std::uint32_t>> layerBoxes_;
  QComboBox* visionSource_ = nullptr;
  QComboBox* visionCamera_ = nullptr;
  QLabel* visionInfo_ = nullptr;
  // Calibration
  ImageWidget* calibImage_ = nullptr;
  CloudWidget* cloud_ = nullptr;
  QComboBox* trainColour_ = nullptr;
  QCheckBox* showClasses_ = nullptr;
  QLineEdit* tablePath_ = nullptr;
  QLabel* calibInfo_ = nullptr;
  // Graph
  PlotWidget* plot_ = nullptr;
  // Kinematic calibration
  ImageWidget* kinImage_ = nullptr;
  QComboBox* kinCamera_ = nullptr;
  std::array<QDoubleSpinBox*, 3> offsetBoxes_{};  // yaw, pitch, roll (deg)
  std::array<CameraOffsets, 2> offsets_{};        // by camera
  // Camera
  std::vector<CameraControl> controls_;
  std::vector<QSpinBox*> controlBoxes_;
  QComboBox* settingsCamera_ = nullptr;
  std::vector<int> sentValues_;  // what the robot was last sent, per control (-1: nothing yet)
  void sendCameraSettings(const std::vector<CameraControl>& c, bool all);
  QLabel* entropy_ = nullptr;
};

}  // namespace offnao::tool
