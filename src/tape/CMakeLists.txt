dynalist_module(tape dynalist_numeric dynalist_deck dynalist_io Boost::headers)
