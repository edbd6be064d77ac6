#include "openai_reasoner.hpp"

#include <bcse/plugin.hpp>

static void register_stages(bcse::Registrar& r) {
  r.add<bcse::reasoner_openai::OpenAiReasoner>(bcse::reasoner_openai::OpenAiReasoner::spec());
}

BCSE_PLUGIN("bcse_reasoner_openai", "1.0.0", register_stages)
