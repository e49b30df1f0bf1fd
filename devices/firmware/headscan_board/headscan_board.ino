// headscan board firmware, protocol version 1 (docs/hardware.md).
//
// Arduino Mega 2560 with a GY-80 (L3G4200D gyroscope, ADXL345 accelerometer,
// HMC5883L compass; the BMP085 is unused) on I2C, two DC gear motors behind
// an L298N driver, and two quadrature wheel encoders of 663 pulses per turn.
// It streams IMU samples at 100 Hz and encoder counts at 50 Hz, runs the PID
// wheel-speed loop at 50 Hz, and halts the motors on an emergency stop or
// when the host has sent nothing valid for 250 ms.
//
// Built with the Arduino IDE or arduino-cli (board "Arduino Mega or Mega
// 2560"); it is not part of the CMake build. docs/hardware.md says how to
// flash it and how everything is wired.

#include <EEPROM.h>
#include <Wire.h>
#include <avr/wdt.h>

// ---- protocol (the host's devices/arduino/protocol.h) -----------------------
const uint8_t PROTOCOL_VERSION = 1;
const uint8_t FW_MAJOR = 1, FW_MINOR = 0;
const uint8_t SYNC0 = 0xA5, SYNC1 = 0x5A;
const uint8_t MAX_PAYLOAD = 64;
enum : uint8_t {
  T_HELLO = 0x01, T_IMU = 0x02, T_ODOMETRY = 0x03, T_STATUS = 0x04, T_ACK = 0x05,
  T_HELLO_REQUEST = 0x10, T_START = 0x11, T_STOP = 0x12, T_SET_SPEEDS = 0x13,
  T_STATUS_REQUEST = 0x14, T_HEARTBEAT = 0x15, T_ESTOP = 0x16
};
enum : uint8_t { S_IDLE = 0, S_RUNNING = 1, S_ESTOPPED = 2, S_WATCHDOG = 3 };
enum : uint8_t {
  F_WATCHDOG = 0x01, F_ESTOP = 0x02, F_IMU = 0x04, F_MOTOR_STALL = 0x08, F_RX_ERROR = 0x10
};
enum : uint8_t { ACK_OK = 0, ACK_BAD_PAYLOAD = 1, ACK_REFUSED = 2, ACK_UNKNOWN = 3 };

// ---- wiring (docs/hardware.md, "Wiring") -------------------------------------
const uint8_t PIN_ENC_LEFT_A = 2;    // INT4
const uint8_t PIN_ENC_RIGHT_A = 3;   // INT5
const uint8_t PIN_ENC_LEFT_B = 4;
const uint8_t PIN_ENC_RIGHT_B = 5;
const uint8_t PIN_LEFT_PWM = 9;      // L298N ENA
const uint8_t PIN_LEFT_IN1 = 8;
const uint8_t PIN_LEFT_IN2 = 7;
const uint8_t PIN_RIGHT_PWM = 10;    // L298N ENB
const uint8_t PIN_RIGHT_IN3 = 12;
const uint8_t PIN_RIGHT_IN4 = 11;
// I2C: SDA on 20, SCL on 21 (the Mega's TWI pins), GY-80 powered from 5 V.

// ---- sensors ---------------------------------------------------------------------
const uint8_t L3G_ADDR = 0x69;       // L3G4200D, SDO pulled high on the GY-80
const uint8_t L3G_WHO_AM_I = 0x0F;   // reads 0xD3
const uint8_t L3G_CTRL_REG1 = 0x20;
const uint8_t L3G_CTRL_REG4 = 0x23;
const uint8_t L3G_OUT_X_L = 0x28;
const uint8_t ADXL_ADDR = 0x53;      // ADXL345, ALT ADDRESS low
const uint8_t ADXL_DEVID = 0x00;     // reads 0xE5
const uint8_t ADXL_BW_RATE = 0x2C;
const uint8_t ADXL_POWER_CTL = 0x2D;
const uint8_t ADXL_DATA_FORMAT = 0x31;
const uint8_t ADXL_DATAX0 = 0x32;
const uint8_t HMC_ADDR = 0x1E;       // HMC5883L
const uint8_t HMC_CONFIG_A = 0x00;
const uint8_t HMC_CONFIG_B = 0x01;
const uint8_t HMC_MODE = 0x02;
const uint8_t HMC_DATA_X_MSB = 0x03; // X, Z, Y, each big-endian
const uint8_t HMC_ID_A = 0x0A;       // 'H', '4', '3'

// Scales sent in the Hello: 8.75 mdps/LSB at +-250 dps; 3.9 mg/LSB in full
// resolution; 1090 LSB/gauss at +-1.3 Ga (1 gauss = 100 uT).
const float GYRO_SCALE = 8.75e-3f * 3.14159265f / 180.0f;  // rad/s per LSB
const float ACCEL_SCALE = 3.9e-3f * 9.80665f;              // m/s^2 per LSB
const float MAG_SCALE = 100.0f / 1090.0f;                  // uT per LSB

// ---- robot -----------------------------------------------------------------------
const uint16_t TICKS_PER_REV = 663;
const uint32_t WHEEL_RADIUS_UM = 32500;
const uint32_t TRACK_UM = 206897;
const uint16_t IMU_PERIOD_US = 10000;      // 100 Hz
const uint16_t CONTROL_PERIOD_US = 20000;  // 50 Hz: PID and odometry
const uint16_t HOST_WATCHDOG_MS = 250;
float KP = 6.0f, KI = 40.0f;               // PWM counts per rpm of error (and per rpm*s)

volatile int32_t g_ticks_left = 0, g_ticks_right = 0;

void isrLeft() { g_ticks_left += digitalRead(PIN_ENC_LEFT_B) ? -1 : 1; }
void isrRight() { g_ticks_right += digitalRead(PIN_ENC_RIGHT_B) ? 1 : -1; }  // mirrored motor

struct Wheel {
  float target_rpm = 0, measured_rpm = 0, integral = 0;
  int16_t pwm = 0;
  int32_t last_ticks = 0;
  uint8_t stalled_periods = 0;
};
Wheel g_left, g_right;
uint8_t g_state = S_IDLE, g_faults = 0;
bool g_streaming = false;
uint16_t g_seq[256];
uint32_t g_boot_id = 0;
uint32_t g_last_host_ms = 0;
uint16_t g_rx_errors = 0;
uint32_t g_next_imu = 0, g_next_control = 0;

// ---- framing -----------------------------------------------------------------------
uint16_t crc16(const uint8_t* p, uint8_t n, uint16_t crc) {
  while (n--) {
    crc ^= (uint16_t)(*p++) << 8;
    for (uint8_t b = 0; b < 8; ++b) crc = (crc & 0x8000) ? (crc << 1) ^ 0x1021 : crc << 1;
  }
  return crc;
}

// The AVR core's transmit buffer holds 64 bytes (5.6 ms at 115200 baud).
// Stream frames are droppable: when the host stopped reading they are lost
// (their sequence number is used, so the host sees the loss) rather than
// blocking the control loop. Hello, Status and Ack wait for room.
void sendFrame(uint8_t type, const uint8_t* payload, uint8_t n, bool droppable = false) {
  uint8_t h[10];
  const uint32_t t = micros();
  const uint16_t seq = g_seq[type]++;
  h[0] = SYNC0; h[1] = SYNC1; h[2] = n; h[3] = type;
  h[4] = seq; h[5] = seq >> 8;
  h[6] = t; h[7] = t >> 8; h[8] = t >> 16; h[9] = t >> 24;
  uint16_t crc = crc16(h + 2, 8, 0xFFFF);
  crc = crc16(payload, n, crc);
  if (droppable && Serial.availableForWrite() < n + 12) return;
  Serial.write(h, 10);
  Serial.write(payload, n);
  Serial.write((uint8_t)crc);
  Serial.write((uint8_t)(crc >> 8));
}

struct Buf {
  uint8_t b[MAX_PAYLOAD];
  uint8_t n = 0;
  void u8(uint8_t v) { b[n++] = v; }
  void u16(uint16_t v) { u8(v); u8(v >> 8); }
  void u32(uint32_t v) { u16(v); u16(v >> 16); }
  void f32(float v) { uint32_t u; memcpy(&u, &v, 4); u32(u); }
};

void sendAck(uint8_t type, uint16_t seq, uint8_t result) {
  Buf b; b.u8(type); b.u16(seq); b.u8(result);
  sendFrame(T_ACK, b.b, b.n);
}

void sendHello() {
  Buf b;
  b.u8(PROTOCOL_VERSION); b.u8(FW_MAJOR); b.u8(FW_MINOR); b.u8(0);
  const char id[8] = {'M', 'E', 'G', 'A', '-', '0', '0', '1'};
  for (uint8_t i = 0; i < 8; ++i) b.u8(id[i]);
  b.u32(g_boot_id);
  b.u16(1000000UL / IMU_PERIOD_US); b.u16(1000000UL / CONTROL_PERIOD_US);
  b.u16(TICKS_PER_REV); b.u16(HOST_WATCHDOG_MS);
  b.f32(GYRO_SCALE); b.f32(ACCEL_SCALE); b.f32(MAG_SCALE);
  b.u32(WHEEL_RADIUS_UM); b.u32(TRACK_UM);
  sendFrame(T_HELLO, b.b, b.n);
}

void sendStatus() {
  Buf b;
  b.u8(g_state); b.u8(g_faults);
  b.u16((int16_t)(g_left.target_rpm * 100)); b.u16((int16_t)(g_right.target_rpm * 100));
  b.u16((int16_t)(g_left.measured_rpm * 100)); b.u16((int16_t)(g_right.measured_rpm * 100));
  b.u16(g_left.pwm); b.u16(g_right.pwm);
  b.u16(g_rx_errors);
  sendFrame(T_STATUS, b.b, b.n);
}

// ---- motors ------------------------------------------------------------------------
void drive(uint8_t pwm_pin, uint8_t in_a, uint8_t in_b, int16_t pwm) {
  digitalWrite(in_a, pwm > 0 ? HIGH : LOW);
  digitalWrite(in_b, pwm < 0 ? HIGH : LOW);
  analogWrite(pwm_pin, pwm > 0 ? pwm : -pwm);
}

void haltMotors(uint8_t state, uint8_t fault) {
  // Both inputs high with the enable on brakes an L298N bridge: the robot
  // stops within a few centimetres instead of coasting.
  digitalWrite(PIN_LEFT_IN1, HIGH); digitalWrite(PIN_LEFT_IN2, HIGH);
  digitalWrite(PIN_RIGHT_IN3, HIGH); digitalWrite(PIN_RIGHT_IN4, HIGH);
  analogWrite(PIN_LEFT_PWM, 255); analogWrite(PIN_RIGHT_PWM, 255);
  g_left.pwm = g_right.pwm = 0;
  g_left.integral = g_right.integral = 0;
  g_left.target_rpm = g_right.target_rpm = 0;
  g_state = state;
  g_faults |= fault;
}

void pidStep(Wheel& w, int32_t ticks, uint8_t pwm_pin, uint8_t in_a, uint8_t in_b, float dt) {
  const int32_t d = ticks - w.last_ticks;
  w.last_ticks = ticks;
  w.measured_rpm = d * 60.0f / (TICKS_PER_REV * dt);
  const float e = w.target_rpm - w.measured_rpm;
  float u = KP * e + KI * (w.integral + e * dt);
  if (u > 255) u = 255;
  else if (u < -255) u = -255;
  else w.integral += e * dt;  // anti-windup: integrate only while not saturated
  w.pwm = (int16_t)u;
  // Full PWM and no pulses for half a second: a blocked wheel.
  w.stalled_periods = (abs(w.pwm) == 255 && d == 0) ? w.stalled_periods + 1 : 0;
  if (w.stalled_periods > 25) haltMotors(S_ESTOPPED, F_MOTOR_STALL);
  else drive(pwm_pin, in_a, in_b, w.pwm);
}

// ---- I2C sensors -------------------------------------------------------------------
void writeReg(uint8_t addr, uint8_t reg, uint8_t v) {
  Wire.beginTransmission(addr);
  Wire.write(reg);
  Wire.write(v);
  if (Wire.endTransmission() != 0) g_faults |= F_IMU;
}

bool readRegs(uint8_t addr, uint8_t reg, uint8_t* out, uint8_t n) {
  Wire.beginTransmission(addr);
  Wire.write(reg);
  if (Wire.endTransmission(false) != 0) return false;
  if (Wire.requestFrom((int)addr, (int)n) != n) return false;
  for (uint8_t i = 0; i < n; ++i) out[i] = Wire.read();
  return true;
}

void setupSensors() {
  uint8_t id[3];
  if (!readRegs(L3G_ADDR, L3G_WHO_AM_I, id, 1) || id[0] != 0xD3) g_faults |= F_IMU;
  writeReg(L3G_ADDR, L3G_CTRL_REG1, 0x0F);   // 100 Hz, 12.5 Hz cut-off, on, X Y Z
  writeReg(L3G_ADDR, L3G_CTRL_REG4, 0x80);   // block data update, +-250 dps
  if (!readRegs(ADXL_ADDR, ADXL_DEVID, id, 1) || id[0] != 0xE5) g_faults |= F_IMU;
  writeReg(ADXL_ADDR, ADXL_BW_RATE, 0x0A);     // 100 Hz
  writeReg(ADXL_ADDR, ADXL_DATA_FORMAT, 0x0B); // full resolution, +-16 g
  writeReg(ADXL_ADDR, ADXL_POWER_CTL, 0x08);   // measure
  if (!readRegs(HMC_ADDR, HMC_ID_A, id, 3) || id[0] != 'H' || id[1] != '4' || id[2] != '3')
    g_faults |= F_IMU;
  writeReg(HMC_ADDR, HMC_CONFIG_A, 0x18);  // 1 sample, 75 Hz, normal bias
  writeReg(HMC_ADDR, HMC_CONFIG_B, 0x20);  // gain 1090 LSB/G (+-1.3 Ga)
  writeReg(HMC_ADDR, HMC_MODE, 0x00);      // continuous
}

// Axes: the GY-80's silkscreen x, y, z; the three chips are mounted along
// them. The host rotates this board frame into the camera frame.
void sendImu() {
  uint8_t g[6], a[6], m[6];
  // 0x80 sets the L3G4200D's register auto-increment.
  const bool ok = readRegs(L3G_ADDR, L3G_OUT_X_L | 0x80, g, 6) && readRegs(ADXL_ADDR, ADXL_DATAX0, a, 6) &&
                  readRegs(HMC_ADDR, HMC_DATA_X_MSB, m, 6);
  if (!ok) {
    g_faults |= F_IMU;
    ++g_seq[T_IMU];  // no sample rather than a made-up one: the host sees the sequence gap
    return;
  }
  Buf b;
  for (uint8_t i = 0; i < 6; i += 2) b.u16(g[i] | (g[i + 1] << 8));  // little-endian
  for (uint8_t i = 0; i < 6; i += 2) b.u16(a[i] | (a[i + 1] << 8));  // little-endian
  b.u16((m[0] << 8) | m[1]);  // x (big-endian)
  b.u16((m[4] << 8) | m[5]);  // y
  b.u16((m[2] << 8) | m[3]);  // z
  sendFrame(T_IMU, b.b, b.n, true);
}

void sendOdometry(int32_t l, int32_t r) {
  Buf b; b.u32(l); b.u32(r);
  sendFrame(T_ODOMETRY, b.b, b.n, true);
}

// ---- host commands -----------------------------------------------------------------
uint8_t g_rx[10 + MAX_PAYLOAD + 2];
uint8_t g_rx_len = 0;

bool speedsOk(const uint8_t* p, float& l, float& r) {
  const int16_t lc = p[0] | (p[1] << 8), rc = p[2] | (p[3] << 8);
  if (abs(lc) > 20000 || abs(rc) > 20000) return false;  // 200 rpm
  l = lc / 100.0f;
  r = rc / 100.0f;
  return true;
}

void onCommand(uint8_t type, uint16_t seq, const uint8_t* p, uint8_t n) {
  g_last_host_ms = millis();
  float l, r;
  switch (type) {
    case T_HELLO_REQUEST: sendHello(); break;
    case T_HEARTBEAT: break;
    case T_STATUS_REQUEST: sendStatus(); break;
    case T_ESTOP:
      haltMotors(S_ESTOPPED, F_ESTOP);
      sendAck(type, seq, ACK_OK);
      sendStatus();
      break;
    case T_STOP:
      haltMotors(S_IDLE, 0);
      g_streaming = false;
      sendAck(type, seq, ACK_OK);
      break;
    case T_START:
    case T_SET_SPEEDS:
      if (n != 4 || !speedsOk(p, l, r)) { sendAck(type, seq, ACK_BAD_PAYLOAD); break; }
      if (type == T_SET_SPEEDS && g_state != S_RUNNING) { sendAck(type, seq, ACK_REFUSED); break; }
      g_left.target_rpm = l;
      g_right.target_rpm = r;
      g_faults &= ~(F_WATCHDOG | F_ESTOP | F_MOTOR_STALL);
      g_state = S_RUNNING;
      g_streaming = true;
      sendAck(type, seq, ACK_OK);
      break;
    default: sendAck(type, seq, ACK_UNKNOWN); break;
  }
}

void readHost() {
  while (Serial.available()) {
    const uint8_t c = Serial.read();
    if (g_rx_len == 0 && c != SYNC0) continue;
    if (g_rx_len == 1 && c != SYNC1) { g_rx_len = (c == SYNC0) ? 1 : 0; continue; }
    g_rx[g_rx_len++] = c;
    if (g_rx_len >= 3 && g_rx[2] > MAX_PAYLOAD) { g_rx_len = 0; ++g_rx_errors; g_faults |= F_RX_ERROR; continue; }
    if (g_rx_len < 10 || g_rx_len < 10 + g_rx[2] + 2) continue;
    const uint8_t n = g_rx[2];
    const uint16_t want = g_rx[10 + n] | (g_rx[11 + n] << 8);
    // Host frames are short and commands idempotent: a corrupted one is
    // dropped whole (the host retries), without the host decoder's rescan.
    if (crc16(g_rx + 2, 8 + n, 0xFFFF) == want)
      onCommand(g_rx[3], g_rx[4] | (g_rx[5] << 8), g_rx + 10, n);
    else { ++g_rx_errors; g_faults |= F_RX_ERROR; }
    g_rx_len = 0;
  }
}

// ---- main ----------------------------------------------------------------------------
void setup() {
  wdt_disable();
  // A boot counter in EEPROM: the host tells a reset (new id) from a glitch.
  uint32_t boots;
  EEPROM.get(0, boots);
  EEPROM.put(0, ++boots);
  g_boot_id = boots ^ ((uint32_t)analogRead(A0) << 16);
  pinMode(PIN_ENC_LEFT_A, INPUT_PULLUP); pinMode(PIN_ENC_LEFT_B, INPUT_PULLUP);
  pinMode(PIN_ENC_RIGHT_A, INPUT_PULLUP); pinMode(PIN_ENC_RIGHT_B, INPUT_PULLUP);
  pinMode(PIN_LEFT_PWM, OUTPUT); pinMode(PIN_LEFT_IN1, OUTPUT); pinMode(PIN_LEFT_IN2, OUTPUT);
  pinMode(PIN_RIGHT_PWM, OUTPUT); pinMode(PIN_RIGHT_IN3, OUTPUT); pinMode(PIN_RIGHT_IN4, OUTPUT);
  haltMotors(S_IDLE, 0);
  attachInterrupt(digitalPinToInterrupt(PIN_ENC_LEFT_A), isrLeft, RISING);
  attachInterrupt(digitalPinToInterrupt(PIN_ENC_RIGHT_A), isrRight, RISING);
  Serial.begin(115200);
  Wire.begin();
  Wire.setClock(400000);  // all three chips support fast mode
  setupSensors();
  sendHello();  // unasked: a host already listening learns of the reset
  // The AVR's own watchdog resets the board if this loop ever hangs (an I2C
  // bus lock-up); the reset stops the motors (pins return to inputs).
  wdt_enable(WDTO_250MS);
  g_next_imu = g_next_control = micros();
}

void loop() {
  wdt_reset();
  readHost();
  if (g_state == S_RUNNING && millis() - g_last_host_ms > HOST_WATCHDOG_MS) {
    haltMotors(S_WATCHDOG, F_WATCHDOG);
    sendStatus();
  }
  const uint32_t now = micros();
  if (g_streaming && (int32_t)(now - g_next_imu) >= 0) {
    g_next_imu += IMU_PERIOD_US;
    sendImu();
  }
  if ((int32_t)(now - g_next_control) >= 0) {
    g_next_control += CONTROL_PERIOD_US;
    noInterrupts();
    const int32_t l = g_ticks_left, r = g_ticks_right;
    interrupts();
    if (g_state == S_RUNNING) {
      pidStep(g_left, l, PIN_LEFT_PWM, PIN_LEFT_IN1, PIN_LEFT_IN2, CONTROL_PERIOD_US * 1e-6f);
      pidStep(g_right, r, PIN_RIGHT_PWM, PIN_RIGHT_IN3, PIN_RIGHT_IN4, CONTROL_PERIOD_US * 1e-6f);
    } else {
      g_left.last_ticks = l;
      g_right.last_ticks = r;
    }
    if (g_streaming) sendOdometry(l, r);
  }
}
