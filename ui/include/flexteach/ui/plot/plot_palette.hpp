#pragma once
// The plot theme's series colours, in one place: view models pick a colour by name here and never
// write one. The plot component adapts them to a dark theme (plot_theme.cpp, adapt()). Header of
// the presenters' target: QtGui only.

#include <array>

#include <QColor>

namespace flexteach::ui::palette {

inline const QColor kBlue{0x1f, 0x6f, 0xc5};    // the motor, the first of a kind
inline const QColor kRed{0xd6, 0x3a, 0x2f};     // the uncompensated load, the second
inline const QColor kGreen{0x2a, 0x9d, 0x3f};   // the load
inline const QColor kOrange{0xe6, 0x7e, 0x22};  // the taught data
inline const QColor kPurple{0x8e, 0x44, 0xad};  // the ideal H·r
inline const QColor kTeal{0x16, 0xa0, 0x85};
inline const QColor kPumpkin{0xd3, 0x54, 0x00};
inline const QColor kConcrete{0x7f, 0x8c, 0x8d};
inline const QColor kCrimson{0xc0, 0x39, 0x2b};
inline const QColor kNavy{0x27, 0x60, 0x9e};
inline const QColor kSkyBlue{0x5d, 0xad, 0xe2};    // the uncompensated motor
inline const QColor kAmber{0xe0, 0x8a, 0x00};      // a fit
inline const QColor kGrey{0x70, 0x70, 0x70};       // objectives, commands, measurements
inline const QColor kLightGrey{0x80, 0x80, 0x80};  // a model next to a measurement
inline const QColor kSignal{0xc0, 0x1c, 0x28};     // limits and spikes
inline const QColor kResonance{0xb0, 0x40, 0xb0};  // resonance lines and excitation bands
inline const QColor kAntiResonance{0x20, 0x90, 0x90};

// A sequence of like series (axes, shapers), each distinct from its neighbours.
inline const std::array<QColor, 8> kSeries{kBlue,   kRed,  kGreen,    kOrange,
                                           kPurple, kTeal, kConcrete, kCrimson};
// Series added to a plot whose main colours are taken (overlays, a study's extra curves).
inline const std::array<QColor, 6> kExtra{kPurple, kTeal, kPumpkin, kConcrete, kCrimson, kNavy};

}  // namespace flexteach::ui::palette
