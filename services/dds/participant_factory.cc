#include "services/dds/participant_factory.h"

#include "common/dds/participant_options.h"

namespace mocam::services {

std::shared_ptr<dds::Participant> MakeParticipant(const DdsCliOptions& options,
                                                  const std::string& name) {
  dds::ParticipantOptions p;
  if (!options.profile.empty()) {
    p.profile = dds::ParseProfile(options.profile);
    if (!p.profile) {
      throw dds::DdsConfigError("--profile " + options.profile +
                                ": must be local, lan or discovery-server");
    }
  }
  p.domain_id = options.domain;
  p.interface = options.interface;
  p.discovery_server = options.discovery_server;
  p.team = options.team;
  p.name = name;
  return dds::Participant::Create(p);
}

}  // namespace mocam::services
