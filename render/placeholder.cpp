namespace motex::render {}
