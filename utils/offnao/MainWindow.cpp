#include "MainWindow.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTcpSocket>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <fstream>

#include "Widgets.hpp"

namespace offnao::tool {

namespace {
constexpr float kDeg = 3.14159265f / 180;

const vision::VisionFrame* detections(const RobotState& s) {
  return s.perception ? &s.perception->detections : nullptr;
}
// The frame the detections are of (the perception record names the camera), else the newest.
const recording::CameraRecord* frameFor(const RobotState& s, std::optional<kinematics::Camera> camera) {
  if (!camera && s.perception) camera = s.perception->detections.camera;
  if (camera) {
    const auto& f = s.frame[*camera == kinematics::Camera::Top ? 0 : 1];
    if (f) return &*f;
  }
  for (const auto& f : s.frame)
    if (f) return &*f;
  return nullptr;
}
QString num(double v, int prec = 1) { return QString::number(v, 'f', prec); }
}  // namespace

const std::vector<std::string>& MainWindow::tabNames() {
  static const std::vector<std::string> names = {"overview", "vision", "calibration", "graph", "kinematics", "camera"};
  return names;
}

MainWindow::MainWindow(WindowOptions options)
    : options_(std::move(options)), plots_(sensorPlotGroups()), controls_(defaultCameraControls()) {
  setWindowTitle("Off-Nao");
  if (!options_.colourTable.empty()) {
    try {
      table_ = std::make_shared<const vision::ColourTable>(vision::ColourTable::load(options_.colourTable));
      rerun_ = std::make_unique<VisionRerun>(table_);
    } catch (const std::exception& e) {
      lastError_ = e.what();
    }
  }
  auto* central = new QWidget;
  auto* layout = new QVBoxLayout(central);
  tabs_ = new QTabWidget;
  tabs_->addTab(makeOverview(), "Overview");
  tabs_->addTab(makeVision(), "Vision");
  tabs_->addTab(makeCalibration(), "Calibration");
  tabs_->addTab(makeGraph(), "Graph");
  tabs_->addTab(makeKinematics(), "Kinematic calibration");
  tabs_->addTab(makeCamera(), "Camera");
  layout->addWidget(tabs_, 1);
  QObject::connect(tabs_, &QTabWidget::currentChanged, this, [this] { refresh(); });
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setEnabled(false);
  QObject::connect(slider_, &QSlider::valueChanged, this, [this](int v) { showFrame(static_cast<std::size_t>(v)); });
  layout->addWidget(slider_);
  status_ = new QLabel("no robot, no recording");
  statusBar()->addWidget(status_, 1);
  setCentralWidget(central);
  resize(1200, 800);
  // §3.4.3: the remote command goes out again every 100 ms while remote control is on.
  remoteTimer_ = new QTimer(this);
  QObject::connect(remoteTimer_, &QTimer::timeout, this, [this] {
    remote_.tick(0.1f);
    const recording::json c = remote_.command();
    if (!c.is_null() && connected()) sendCommand("remote", c);
  });
  remoteTimer_->start(100);
  if (!lastError_.empty()) status_->setText(QString::fromStdString(lastError_));
}

MainWindow::~MainWindow() = default;

// --- Tabs ---

QWidget* MainWindow::makeOverview() {
  auto* w = new QSplitter(Qt::Horizontal);
  auto* left = new QSplitter(Qt::Vertical);
  overviewImage_ = new ImageWidget;
  field_ = new FieldWidget;
  left->addWidget(overviewImage_);
  left->addWidget(field_);
  w->addWidget(left);
  data_ = new QTableWidget(0, 2);
  data_->setHorizontalHeaderLabels({"value", ""});
  data_->horizontalHeader()->setStretchLastSection(true);
  data_->verticalHeader()->setVisible(false);
  data_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  w->addWidget(data_);
  w->setStretchFactor(0, 3);
  w->setStretchFactor(1, 1);
  return w;
}

QWidget* MainWindow::makeVision() {
  auto* w = new QWidget;
  auto* h = new QHBoxLayout(w);
  visionImage_ = new ImageWidget;
  h->addWidget(visionImage_, 1);
  auto* side = new QVBoxLayout;
  visionSource_ = new QComboBox;
  visionSource_->addItems({"robot's detections", "re-run vision here"});
  side->addWidget(visionSource_);
  visionCamera_ = new QComboBox;
  visionCamera_->addItems({"camera of the detections", "top", "bottom"});
  side->addWidget(visionCamera_);
  const std::vector<std::pair<const char*, std::uint32_t>> layers = {
      {"ball", kBall}, {"goal posts", kPosts}, {"robots", kRobots}, {"field edges", kFieldEdges},
      {"field-line points", kLinePoints}, {"horizon", kHorizon}, {"field lines (kinematics)", kFieldLines}};
  for (const auto& [name, bit] : layers) {
    auto* box = new QCheckBox(name);
    box->setChecked(bit != kFieldLines && bit != kHorizon);
    QObject::connect(box, &QCheckBox::toggled, this, [this] { refreshVision(); });
    layerBoxes_.emplace_back(box, bit);
    side->addWidget(box);
  }
  QObject::connect(visionSource_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { refreshVision(); });
  QObject::connect(visionCamera_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { refreshVision(); });
  visionInfo_ = new QLabel;
  visionInfo_->setWordWrap(true);
  side->addWidget(visionInfo_);
  side->addStretch(1);
  h->addLayout(side);
  return w;
}

QWidget* MainWindow::makeCalibration() {
  auto* w = new QWidget;
  auto* h = new QHBoxLayout(w);
  calibImage_ = new ImageWidget;
  h->addWidget(calibImage_, 2);
  auto* side = new QVBoxLayout;
  side->addWidget(new QLabel("Drag a rectangle on the image to add it as samples of:"));
  trainColour_ = new QComboBox;
  for (int c = vision::Green; c < vision::Background; ++c)
    trainColour_->addItem(QString::fromStdString(std::string(vision::colourNames[static_cast<std::size_t>(c)])), c);
  side->addWidget(trainColour_);
  showClasses_ = new QCheckBox("show the table's classes");
  showClasses_->setChecked(true);
  QObject::connect(showClasses_, &QCheckBox::toggled, this, [this] { refreshCalibration(); });
  side->addWidget(showClasses_);
  tablePath_ = new QLineEdit("offnao-trained.ctable");
  side->addWidget(tablePath_);
  auto* save = new QPushButton("Save colour table");
  QObject::connect(save, &QPushButton::clicked, this, [this] {
    try {
      training_.saveTable(tablePath_->text().toStdString());
      calibInfo_->setText("saved " + tablePath_->text());
    } catch (const std::exception& e) {
      calibInfo_->setText(QString("not saved: ") + e.what());
    }
  });
  side->addWidget(save);
  calibInfo_ = new QLabel;
  calibInfo_->setWordWrap(true);
  side->addWidget(calibInfo_);
  cloud_ = new CloudWidget;
  cloud_->onTurn = [this](float dy, float dp) {
    cloudYaw_ += dy;
    cloudPitch_ += dp;
    refreshCalibration();
  };
  side->addWidget(cloud_, 1);
  h->addLayout(side, 1);
  calibImage_->onRect = [this](int u0, int v0, int u1, int v1) {
    const recording::CameraRecord* f = frameFor(state_, std::nullopt);
    if (!f) return;
    const auto c = static_cast<vision::Colour>(trainColour_->currentData().toInt());
    const long n = training_.addRect(*f, u0, v0, u1, v1, c);
    trained_ = std::make_unique<vision::ColourTable>(training_.compile());
    calibInfo_->setText(QString("%1 samples of %2 (%3 in all)")
                            .arg(n)
                            .arg(QString::fromStdString(std::string(vision::colourNames[c])))
                            .arg(training_.samples()));
    refreshCalibration();
  };
  return w;
}

QWidget* MainWindow::makeGraph() {
  plot_ = new PlotWidget;
  plot_->show(&plots_);
  return plot_;
}

QWidget* MainWindow::makeKinematics() {
  auto* w = new QWidget;
  auto* h = new QHBoxLayout(w);
  kinImage_ = new ImageWidget;
  h->addWidget(kinImage_, 1);
  auto* form = new QFormLayout;
  kinCamera_ = new QComboBox;
  kinCamera_->addItems({"top", "bottom"});
  form->addRow("camera", kinCamera_);
  const char* names[] = {"yaw offset (deg)", "pitch offset (deg)", "roll offset (deg)"};
  for (std::size_t i = 0; i < 3; ++i) {
    offsetBoxes_[i] = new QDoubleSpinBox;
    offsetBoxes_[i]->setRange(-10, 10);
    offsetBoxes_[i]->setSingleStep(0.1);
    offsetBoxes_[i]->setDecimals(2);
    form->addRow(names[i], offsetBoxes_[i]);
    QObject::connect(offsetBoxes_[i], QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] {
      CameraOffsets& o = offsets_[static_cast<std::size_t>(kinCamera_->currentIndex())];
      o.yaw = static_cast<float>(offsetBoxes_[0]->value()) * kDeg;
      o.pitch = static_cast<float>(offsetBoxes_[1]->value()) * kDeg;
      o.roll = static_cast<float>(offsetBoxes_[2]->value()) * kDeg;
      refreshKinematics();
    });
  }
  QObject::connect(kinCamera_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int c) {
    const CameraOffsets o = offsets_[static_cast<std::size_t>(c)];
    for (auto* b : offsetBoxes_) b->blockSignals(true);
    offsetBoxes_[0]->setValue(static_cast<double>(o.yaw / kDeg));
    offsetBoxes_[1]->setValue(static_cast<double>(o.pitch / kDeg));
    offsetBoxes_[2]->setValue(static_cast<double>(o.roll / kDeg));
    for (auto* b : offsetBoxes_) b->blockSignals(false);
    refreshKinematics();
  });
  auto* save = new QPushButton("Save offsets");
  QObject::connect(save, &QPushButton::clicked, this, [this] { saveOffsets(); });
  form->addRow(save);
  // §4.7 live: the robot adds the change to its offsets, applies them from its next frame and
  // keeps them in its kinematics.offsetsfile; its stream then shows the new poses, so the
  // preview's change goes back to 0 (roll stays: runswift has no roll offset).
  auto* sendOffsets = new QPushButton("Send to the robot");
  QObject::connect(sendOffsets, &QPushButton::clicked, this, [this] {
    if (!connected()) return status_->setText("calibration: not connected to a robot");
    sendCommand("calibration", calibrationArgs(offsets_));
    for (CameraOffsets& o : offsets_) o.yaw = o.pitch = 0;
    for (auto* b : {offsetBoxes_[0], offsetBoxes_[1]}) {
      b->blockSignals(true);
      b->setValue(0);
      b->blockSignals(false);
    }
    refreshKinematics();
  });
  form->addRow(sendOffsets);
  form->addRow(new QLabel("The offsets move the robot's recorded or streamed camera pose.\n"
                          "Send: the robot adds the yaw and pitch change to its offsets\n"
                          "at once and saves them (kinematics.cameraoffsetX/Y, §4.7).\n"
                          "Save: a file in runswift's config form (roll as a comment)."));
  h->addLayout(form);
  return w;
}

QWidget* MainWindow::makeCamera() {
  auto* w = new QWidget;
  auto* form = new QFormLayout(w);
  settingsCamera_ = new QComboBox;
  settingsCamera_->addItems({"top", "bottom"});
  form->addRow("camera", settingsCamera_);
  sentValues_.assign(controls_.size(), -1);
  for (const CameraControl& c : controls_) {
    auto* box = new QSpinBox;
    box->setRange(c.min, c.max);
    box->setValue(c.value);
    controlBoxes_.push_back(box);
    form->addRow(QString::fromStdString(c.name), box);
  }
  auto* apply = new QPushButton("Send to the robot");
  QObject::connect(apply, &QPushButton::clicked, this, [this] {
    std::vector<CameraControl> c = controls_;
    for (std::size_t i = 0; i < c.size(); ++i) c[i].value = controlBoxes_[i]->value();
    sendCameraSettings(c, true);
  });
  auto* tune = new QPushButton("Auto Tune (§4.16)");
  QObject::connect(tune, &QPushButton::clicked, this, [this] {
    for (std::size_t i = 0; i < controls_.size(); ++i) controls_[i].value = controlBoxes_[i]->value();
    climb_ = std::make_unique<HillClimb>(controls_);
    climbFrameUs_ = -1;
    autoTuneStep();
  });
  form->addRow(apply);
  form->addRow(tune);
  entropy_ = new QLabel("entropy: no frame");
  form->addRow(entropy_);
  return w;
}

// --- Sources ---

void MainWindow::openRecording(const std::string& path) {
  recording_ = std::make_unique<RecordingModel>(path);
  setWindowTitle(QString::fromStdString("Off-Nao: " + path));
  slider_->blockSignals(true);
  slider_->setRange(0, std::max(0, static_cast<int>(recording_->frames()) - 1));
  slider_->setValue(0);
  slider_->blockSignals(false);
  slider_->setEnabled(recording_->frames() > 1);
  status_->setText(QString("%1: %2 frames, %3 perception, %4 sensor records%5")
                       .arg(QString::fromStdString(path))
                       .arg(recording_->frames())
                       .arg(recording_->perceptions().size())
                       .arg(recording_->sensors().size())
                       .arg(recording_->damage().empty() ? QString() : QString::fromStdString("; " + recording_->damage())));
  showFrame(0);
}

void MainWindow::showFrame(std::size_t index) {
  if (!recording_) return;
  frameIndex_ = index;
  state_ = recording_->at(index);
  // The plots: the sensor records of the 6 s up to this frame (600 at 100 Hz).
  for (auto& g : plots_)
    for (auto& b : g.buffers) b.clear();
  const auto frame = state_.lastFrame();
  const std::int64_t until = frame ? frame->timestampUs : 0;
  for (const TouchFrame& s : recording_->sensors())
    if (s.timestamp <= until && s.timestamp > until - 6'000'000) pushSensors(plots_, s);
  refresh();
}

void MainWindow::connectTo(const QString& host, quint16 port) {
  socket_ = new QTcpSocket(this);
  QObject::connect(socket_, &QTcpSocket::connected, this, [this] {
    send(subscribeMessage({"frames", "perception", "sensors"}, options_.rateHz));
    status_->setText("connected");
  });
  QObject::connect(socket_, &QTcpSocket::readyRead, this, [this] { readSocket(); });
  QObject::connect(socket_, &QTcpSocket::errorOccurred, this, [this](QAbstractSocket::SocketError) {
    lastError_ = socket_->errorString().toStdString();
    status_->setText("stream: " + socket_->errorString());
  });
  socket_->connectToHost(host, port);
}

bool MainWindow::connected() const { return socket_ && socket_->state() == QAbstractSocket::ConnectedState; }

void MainWindow::readSocket() {
  const QByteArray bytes = socket_->readAll();
  splitter_.feed(reinterpret_cast<const std::uint8_t*>(bytes.constData()), static_cast<std::size_t>(bytes.size()));
  std::vector<std::uint8_t> payload;
  bool changed = false;
  while (splitter_.next(payload)) {
    changed = applyPayload(state_, counts_, payload) || changed;
    if (state_.sensors && state_.sensors->timestamp != lastPlottedUs_) {
      pushSensors(plots_, *state_.sensors);
      lastPlottedUs_ = state_.sensors->timestamp;
    }
  }
  if (splitter_.broken()) {
    lastError_ = "the stream sent a length of " + std::to_string(splitter_.badLength()) + " bytes: closed";
    status_->setText(QString::fromStdString(lastError_));
    socket_->abort();
    return;
  }
  if (changed) {
    refresh();
    status_->setText(QString("%1: %2 messages, %3 frames, %4 MB%5")
                         .arg(QString::fromStdString(state_.robot))
                         .arg(counts_.messages)
                         .arg(counts_.frames)
                         .arg(static_cast<double>(counts_.bytes) / 1e6, 0, 'f', 1)
                         .arg(state_.lastReply.empty() ? QString() : QString::fromStdString("; " + state_.lastReply)));
  }
  if (climb_ && !climb_->done()) autoTuneStep();
}

void MainWindow::send(const std::vector<std::uint8_t>& m) {
  if (connected()) socket_->write(reinterpret_cast<const char*>(m.data()), static_cast<qint64>(m.size()));
}

void MainWindow::sendCommand(const std::string& command, const recording::json& args) {
  if (!connected()) {
    status_->setText(QString::fromStdString(command + ": not connected to a robot"));
    return;
  }
  send(commandMessage(options_.secret, command, args));
  ++commandsSent_;
}

// --- Refresh ---

void MainWindow::refresh() {
  // Only the tab on show: a stream refreshes 30 times a second, and the vision re-run and the
  // colour cloud are not free. Changing tabs refreshes the new one.
  switch (tabs_->currentIndex()) {
    case 1: refreshVision(); return;
    case 2: refreshCalibration(); return;
    case 3: plot_->show(&plots_); return;
    case 4: refreshKinematics(); return;
    case 5: refreshCamera(); return;
    default: break;
  }
  const recording::CameraRecord* f = frameFor(state_, std::nullopt);
  const vision::VisionFrame* d = detections(state_);
  std::vector<Shape> shapes;
  if (f && d) shapes = detectionShapes(*d, kDetectionLayers, f->width, f->height);
  overviewImage_->show(f, shapes);
  field_->show(state_.perception ? std::optional<FieldScene>(fieldScene(state_.perception->localisation, state_.perception->team, state_.perception->teamNowUs)) : std::nullopt);
  fillDataList();
}

void MainWindow::fillDataList() {
  std::vector<std::pair<QString, QString>> rows;
  rows.emplace_back("robot", QString::fromStdString(state_.robot));
  if (recording_) rows.emplace_back("frame", QString("%1 of %2").arg(frameIndex_ + 1).arg(recording_->frames()));
  if (socket_) {
    rows.emplace_back("messages", QString::number(counts_.messages));
    rows.emplace_back("frames received", QString::number(counts_.frames));
    rows.emplace_back("MB received", num(static_cast<double>(counts_.bytes) / 1e6));
    rows.emplace_back("damaged", QString::number(counts_.damaged));
  }
  if (const auto f = state_.lastFrame()) {
    rows.emplace_back("camera", kinematics::cameraName(f->which));
    rows.emplace_back("frame us", QString::number(f->timestampUs));
    rows.emplace_back("size", QString("%1x%2").arg(f->width).arg(f->height));
    rows.emplace_back("entropy (bits)", num(imageEntropy(f->yuyv.data(), f->width, f->height), 2));
  }
  if (state_.perception) {
    const auto& p = *state_.perception;
    const auto& l = p.localisation;
    rows.emplace_back("cycle", QString::number(p.cycle));
    rows.emplace_back("ball seen", p.detections.ballSeen ? "yes" : "no");
    if (p.detections.ballSeen)
      rows.emplace_back("ball (u, v, r px)", QString("%1, %2, %3").arg(num(static_cast<double>(p.detections.ball.centreU)))
                                                 .arg(num(static_cast<double>(p.detections.ball.centreV)))
                                                 .arg(num(static_cast<double>(p.detections.ball.radiusPx))));
    rows.emplace_back("posts, robots, line points", QString("%1, %2, %3").arg(p.detections.numPosts).arg(p.detections.numRobots)
                                                        .arg(p.detections.numLinePoints));
    rows.emplace_back("pose (mm, mm, deg)", QString("%1, %2, %3").arg(num(static_cast<double>(l.pose.x), 0))
                                                  .arg(num(static_cast<double>(l.pose.y), 0))
                                                  .arg(num(static_cast<double>(l.pose.theta / kDeg))));
    rows.emplace_back("pose sd (mm, mm, deg)",
                      QString("%1, %2, %3").arg(num(std::sqrt(std::max(0.0, static_cast<double>(l.pose.var[0]))), 0))
                          .arg(num(std::sqrt(std::max(0.0, static_cast<double>(l.pose.var[4]))), 0))
                          .arg(num(std::sqrt(std::max(0.0, static_cast<double>(l.pose.var[8]))) / static_cast<double>(kDeg))));
    rows.emplace_back("filter", QString(l.mode == loc::Mode::Kalman ? "Kalman" : "particle") +
                                    (l.converged ? ", converged" : ", not converged"));
    rows.emplace_back("ball (field mm)", l.ballEgo.valid ? QString("%1, %2").arg(num(static_cast<double>(l.ballEgo.x), 0))
                                                               .arg(num(static_cast<double>(l.ballEgo.y), 0))
                                                         : QString("none"));
    rows.emplace_back("obstacles", QString::number(l.numObstacles));
    const auto text = [](std::string_view v) { return QString::fromUtf8(v.data(), static_cast<int>(v.size())); };
    rows.emplace_back("game state, score", QString("%1%2, %3:%4 (%5)").arg(text(gc::name(p.game.state)))
                                               .arg(p.game.penalised ? ", penalised" : "").arg(p.game.ourScore)
                                               .arg(p.game.opponentScore).arg(text(gc::name(p.game.source))));
    // What each team-mate's newest packet said (§3.4.2).
    int heard = 0;
    for (std::size_t n = 1; n < p.team.mates.size(); ++n) {
      const teamcomm::Teammate& m = p.team.mates[n];
      if (!m.present) continue;
      ++heard;
      const double ageS = static_cast<double>(m.ageUs(p.teamNowUs)) / 1e6;
      rows.emplace_back(QString("team-mate %1").arg(n),
                        QString("%1, %2, %3 deg; %4; %5 s old")
                            .arg(num(static_cast<double>(m.packet.pose[0]), 0)).arg(num(static_cast<double>(m.packet.pose[1]), 0))
                            .arg(num(static_cast<double>(m.packet.pose[2] / kDeg)))
                            .arg(m.packet.flags & teamcomm::kFlagPenalised ? "penalised"
                                 : m.packet.flags & teamcomm::kFlagFallen  ? "fallen"
                                 : m.packet.action < ActionCommand::Body::NUMBER_OF_ACTION_TYPES
                                     ? text(ActionCommand::name(static_cast<ActionCommand::Body::ActionType>(m.packet.action)))
                                     : QString("action %1").arg(m.packet.action))
                            .arg(num(ageS, 2)));
    }
    if (!heard) rows.emplace_back("team-mates", "none heard");
    rows.emplace_back("action", QString::fromStdString(std::string(ActionCommand::name(p.action.body.actionType))));
  }
  if (state_.sensors) {
    const auto& s = state_.sensors->sensors.sensors;
    rows.emplace_back("battery", QString("%1 %, %2 A").arg(num(static_cast<double>(s[body::Sensors::BatteryCharge]) * 100, 0))
                                     .arg(num(static_cast<double>(s[body::Sensors::BatteryCurrent]), 2)));
    rows.emplace_back("foot weight (kg)", num(static_cast<double>(state_.sensors->sensors.totalFootWeight()), 2));
  }
  rows.emplace_back("remote", QString::fromStdString(remote_.describe()));
  data_->setRowCount(static_cast<int>(rows.size()));
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    data_->setItem(i, 0, new QTableWidgetItem(rows[static_cast<std::size_t>(i)].first));
    data_->setItem(i, 1, new QTableWidgetItem(rows[static_cast<std::size_t>(i)].second));
  }
}

void MainWindow::refreshVision() {
  std::optional<kinematics::Camera> cam;
  if (visionCamera_->currentIndex() == 1) cam = kinematics::Camera::Top;
  if (visionCamera_->currentIndex() == 2) cam = kinematics::Camera::Bottom;
  const recording::CameraRecord* f = frameFor(state_, cam);
  std::uint32_t layers = 0;
  for (const auto& [box, bit] : layerBoxes_)
    if (box->isChecked()) layers |= bit;
  std::vector<Shape> shapes;
  QString info;
  if (f && state_.perception) {
    vision::VisionFrame v;
    if (visionSource_->currentIndex() == 1) {
      if (!rerun_) {
        info = "no colour table (--colour-table): vision cannot run";
      } else {
        try {
          v = rerun_->run(*f, state_.perception->kinematics);
          info = QString("re-run on this frame: ball %1, %2 posts, %3 robots, %4 line points")
                     .arg(v.ballSeen ? "seen" : "not seen").arg(v.numPosts).arg(v.numRobots).arg(v.numLinePoints);
        } catch (const std::exception& e) {
          info = QString("vision refused the frame: ") + e.what();
        }
      }
    } else if (state_.perception->detections.camera == f->which) {
      v = state_.perception->detections;
      info = "the robot's detections";
    } else {
      info = "the robot's detections are of the other camera";
    }
    shapes = detectionShapes(v, layers, f->width, f->height);
    const kinematics::CameraGeometry g = geometryFor(state_.perception->kinematics, f->which, f->width, f->height,
                                                     offsets_[f->which == kinematics::Camera::Top ? 0 : 1]);
    if (layers & kFieldLines)
      for (const Shape& s : fieldLineShapes(g, state_.perception->localisation.pose)) shapes.push_back(s);
    if (layers & kHorizon)
      for (const Shape& s : horizonShapes(g)) shapes.push_back(s);
  }
  visionImage_->show(f, shapes);
  visionInfo_->setText(info);
}

void MainWindow::refreshCalibration() {
  const vision::ColourTable* t = trained_ ? trained_.get() : table_.get();
  const recording::CameraRecord* f = frameFor(state_, std::nullopt);
  calibImage_->show(f, {}, showClasses_->isChecked() ? t : nullptr);
  if (t) cloud_->show(colourCloud(*t, cloudYaw_, cloudPitch_, 2));
}

void MainWindow::refreshKinematics() {
  // The other camera when the chosen one has no frame (a recording of one camera).
  const int chosen = kinCamera_->currentIndex();
  if (!state_.frame[static_cast<std::size_t>(chosen)] && state_.frame[static_cast<std::size_t>(1 - chosen)])
    kinCamera_->setCurrentIndex(1 - chosen);  // its handler loads that camera's offsets and comes back here
  const auto cam = kinCamera_->currentIndex() == 0 ? kinematics::Camera::Top : kinematics::Camera::Bottom;
  const recording::CameraRecord* f = frameFor(state_, cam);
  std::vector<Shape> shapes;
  if (f && f->which == cam && state_.perception) {
    const auto g = geometryFor(state_.perception->kinematics, cam, f->width, f->height,
                               offsets_[static_cast<std::size_t>(kinCamera_->currentIndex())]);
    shapes = fieldLineShapes(g, state_.perception->localisation.pose);
    for (const Shape& s : horizonShapes(g)) shapes.push_back(s);
  }
  kinImage_->show(f && f->which == cam ? f : nullptr, shapes);
}

void MainWindow::refreshCamera() {
  const auto f = state_.lastFrame();
  if (f) entropy_->setText(QString("entropy of the newest frame: %1 bits").arg(imageEntropy(f->yuyv.data(), f->width, f->height), 0, 'f', 3));
}

void MainWindow::startAutoTune(const std::vector<std::pair<std::string, int>>& start) {
  for (std::size_t i = 0; i < controls_.size(); ++i) controls_[i].value = controlBoxes_[i]->value();
  for (const auto& [name, value] : start) {
    auto it = std::find_if(controls_.begin(), controls_.end(), [&](const CameraControl& c) { return c.name == name; });
    if (it == controls_.end()) throw std::invalid_argument("--autotune: no camera control '" + name + "'");
    if (value < it->min || value > it->max)
      throw std::invalid_argument("--autotune: " + name + " is " + std::to_string(it->min) + ".." + std::to_string(it->max));
    it->value = value;
    controlBoxes_[static_cast<std::size_t>(it - controls_.begin())]->setValue(value);
  }
  // The camera the robot streams now is the one tuned.
  if (const auto f = state_.lastFrame()) settingsCamera_->setCurrentIndex(f->which == kinematics::Camera::Top ? 0 : 1);
  sendCameraSettings(controls_, true);
  climb_ = std::make_unique<HillClimb>(controls_);
  climbFrameUs_ = -1;
  tune_ = {};
  tune_.started = true;
  autoTuneStep();
}

void MainWindow::autoTuneStep() {
  // One step per settled frame: measure what the last settings gave, send the next candidate.
  // The frames that arrive right after a send were mostly taken before the robot applied it
  // (the command's trip, the camera's and the stream's queues: measured against the simulator,
  // every trial then measured the old settings and the climb never moved), so the next
  // kSettleFrames new frames are skipped first, counted from when the robot has answered every
  // command sent (it applies a camera control before it answers): counted from the send, a slow
  // robot's answer could come after them, and the start was once measured on the frames from
  // before its settings (entropy 14.74 bits where the dark start gives 13.2; no trial beat it).
  constexpr int kSettleFrames = 3;
  // The frames of the camera being tuned (the other camera's, when the robot streams both or
  // switches, say nothing about these settings).
  const auto& f = state_.frame[static_cast<std::size_t>(settingsCamera_->currentIndex() == 0 ? 0 : 1)];
  if (!climb_ || !f || !connected()) {
    if (climb_ && !connected()) {
      entropy_->setText("Auto Tune needs a robot: a recording's settings cannot change");
      climb_.reset();
    }
    return;
  }
  if (f->timestampUs == climbFrameUs_) return;
  if (climbFrameUs_ >= 0 && counts_.commandReplies < commandsSent_) {  // the robot has not answered yet
    climbFrameUs_ = f->timestampUs;
    return;
  }
  if (climbFrameUs_ >= 0 && climbSettle_ > 0) {
    climbFrameUs_ = f->timestampUs;
    --climbSettle_;
    return;
  }
  if (climbFrameUs_ >= 0) {
    const double e = imageEntropy(f->yuyv.data(), f->width, f->height);
    if (climb_->trials() == 0) tune_.startEntropy = e;
    climb_->report(e);
  }
  climbFrameUs_ = f->timestampUs;
  tune_.trials = climb_->trials();
  tune_.bestEntropy = climb_->bestEntropy();
  tune_.best = climb_->best();
  tune_.done = climb_->done();
  const auto& c = climb_->done() ? climb_->best() : climb_->candidate();
  for (std::size_t i = 0; i < c.size(); ++i) controlBoxes_[i]->setValue(c[i].value);
  sendCameraSettings(c, false);
  climbSettle_ = kSettleFrames;
  entropy_->setText(QString("Auto Tune: %1 trials, best %2 bits%3")
                        .arg(climb_->trials())
                        .arg(climb_->bestEntropy(), 0, 'f', 3)
                        .arg(climb_->done() ? " (done)" : ""));
  if (climb_->done()) climb_.reset();
}

void MainWindow::sendCameraSettings(const std::vector<CameraControl>& c, bool all) {
  // The stream's "camera" command sets one control of one camera (robot/transmitter's protocol):
  // one command each, and during Auto Tune only the controls that changed.
  for (std::size_t i = 0; i < c.size() && i < sentValues_.size(); ++i) {
    if (!all && sentValues_[i] == c[i].value) continue;
    sendCommand("camera", {{"camera", settingsCamera_->currentIndex() == 0 ? "top" : "bottom"},
                           {"control", c[i].name},
                           {"value", c[i].value}});
    sentValues_[i] = c[i].value;
  }
}

void MainWindow::saveOffsets() {
  std::ofstream out(options_.offsetsFile);
  // The config's keys (KinematicsConfig.hpp): X the yaw, Y the pitch offset, in degrees.
  for (int c = 0; c < 2; ++c) {
    const CameraOffsets& o = offsets_[static_cast<std::size_t>(c)];
    const char* name = c == 0 ? "top" : "bottom";
    out << "kinematics.cameraoffsetX" << name << "=" << o.yaw / kDeg << "\n";
    out << "kinematics.cameraoffsetY" << name << "=" << o.pitch / kDeg << "\n";
    out << "# roll " << name << " (deg, not a runswift option yet): " << o.roll / kDeg << "\n";
  }
  status_->setText(out ? QString::fromStdString("offsets saved to " + options_.offsetsFile)
                       : QString::fromStdString("cannot write " + options_.offsetsFile));
}

// --- Keys (§3.4.3: from any tab) ---

void MainWindow::keyPressEvent(QKeyEvent* e) {
  if (e->isAutoRepeat() || !remote_.keyDown(e->key())) return QMainWindow::keyPressEvent(e);
  status_->setText(QString::fromStdString(remote_.describe()));
}

void MainWindow::keyReleaseEvent(QKeyEvent* e) {
  if (e->isAutoRepeat() || !remote_.keyUp(e->key())) return QMainWindow::keyReleaseEvent(e);
}

// --- Screenshots ---

std::vector<std::string> MainWindow::screenshots(const std::string& dir, const std::vector<std::string>& tabs) {
  std::vector<std::string> written;
  QDir().mkpath(QString::fromStdString(dir));
  const auto save = [&](const QImage& im, const std::string& name) {
    const std::string path = dir + "/" + name + ".png";
    if (im.save(QString::fromStdString(path))) written.push_back(path);
  };
  for (const std::string& t : tabs) {
    const auto it = std::find(tabNames().begin(), tabNames().end(), t);
    if (it == tabNames().end()) continue;
    tabs_->setCurrentIndex(static_cast<int>(it - tabNames().begin()));
    QApplication::processEvents();
    save(grab().toImage(), t);
    if (t == "overview") {
      save(overviewImage_->image(), "overview-image");
      std::optional<FieldScene> scene;
      if (state_.perception) scene = fieldScene(state_.perception->localisation, state_.perception->team, state_.perception->teamNowUs);
      save(renderField(scene ? &*scene : nullptr, 740, 540), "overview-field");
    }
    if (t == "vision") save(visionImage_->image(), "vision-image");
    if (t == "kinematics") save(kinImage_->image(), "kinematics-image");
  }
  return written;
}

}  // namespace offnao::tool
