// Symbol visibility for SDK types. Plugins build with hidden visibility; the SDK's
// classes must stay visible so that their single typeinfo lives in libbcse_core.
#pragma once

#define BCSE_API __attribute__((visibility("default")))
