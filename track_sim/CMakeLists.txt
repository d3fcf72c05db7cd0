# track_sim
