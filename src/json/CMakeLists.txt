dynalist_module(json dynalist_numeric nlohmann_json::nlohmann_json)
