// A third-party DISCON library, as a Fortran one behaves, for DisconLaw's
// tests: it pads its message with blanks, demands the blades' pitch plus
// 0.01 rad, and after 1 s warns (infile "warn") or fails (infile "fail").

#include <cmath>
#include <cstring>

extern "C" __attribute__((visibility("default"))) void DISCON(float* swap, int* fail, const char* infile,
                                                              const char*, char* message) {
  const long capacity = std::lround(swap[48]);
  std::memset(message, ' ', static_cast<std::size_t>(capacity - 1));  // Fortran's padding
  message[capacity - 1] = '\0';
  *fail = 0;
  if (std::lround(swap[0]) == -1) return;
  for (int blade = 0; blade < 3; ++blade) swap[41 + blade] = swap[blade == 0 ? 3 : 31 + blade] + 0.01f;
  if (swap[1] > 1.0f && std::strcmp(infile, "warn") == 0) {
    std::memcpy(message, "fake warning", 12);
    *fail = 1;
  }
  if (swap[1] > 1.0f && std::strcmp(infile, "fail") == 0) {
    std::memcpy(message, "fake failure", 12);
    *fail = -1;
  }
}
