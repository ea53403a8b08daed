// Text scanning and formatting for the model file (see model_file.hpp).
