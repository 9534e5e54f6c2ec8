// SPDX-License-Identifier: GPL-3.0-or-later
// `hairflow`: the headless command line (generate, render, head).
#include "cli_commands.h"
#ifdef HF_HAVE_WIDGETS
#include "hf/widgets/offscreen_render.h"
#endif

int main(int argc, char** argv) {
#ifdef HF_HAVE_WIDGETS
  return hf::app::runCli(argc, argv, &hf::widgets::renderResultToPng);
#else
  return hf::app::runCli(argc, argv, {});
#endif
}
